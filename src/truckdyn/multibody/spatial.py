"""Scalar spatial-algebra helpers for the compiled kernels.

Every helper takes and returns plain floats (tuples), never arrays: Numba inlines such calls and
they cost nothing, whereas helpers taking arrays pay reference counting on every call.

Quaternions are scalar-first ``(w, x, y, z)`` (Hamilton product) and rotate body → parent.
Rotation matrices are returned row-major as 9-tuples.
"""

from __future__ import annotations

import math

from numba import njit

_SMALL_ANGLE = 1e-6  # rad: below it the series forms of sin(x)/x and friends are exact to round-off


@njit(cache=True, inline="always")
def quat_to_rot(w: float, x: float, y: float, z: float) -> tuple:
    """Rotation matrix (9-tuple, row-major) of a quaternion; normalises it on the fly."""
    s = 2.0 / (w * w + x * x + y * y + z * z)
    xx, yy, zz = s * x * x, s * y * y, s * z * z
    xy, xz, yz = s * x * y, s * x * z, s * y * z
    wx, wy, wz = s * w * x, s * w * y, s * w * z
    return (
        1.0 - yy - zz, xy - wz, xz + wy,
        xy + wz, 1.0 - xx - zz, yz - wx,
        xz - wy, yz + wx, 1.0 - xx - yy,
    )  # fmt: skip


@njit(cache=True, inline="always")
def axis_angle_to_rot(ax: float, ay: float, az: float, angle: float) -> tuple:
    """Rotation matrix (9-tuple) for ``angle`` [rad] about the unit axis ``(ax, ay, az)``."""
    c = math.cos(angle)
    s = math.sin(angle)
    t = 1.0 - c
    return (
        c + t * ax * ax, t * ax * ay - s * az, t * ax * az + s * ay,
        t * ax * ay + s * az, c + t * ay * ay, t * ay * az - s * ax,
        t * ax * az - s * ay, t * ay * az + s * ax, c + t * az * az,
    )  # fmt: skip


@njit(cache=True, inline="always")
def quat_mul(aw: float, ax: float, ay: float, az: float,
             bw: float, bx: float, by: float, bz: float) -> tuple:  # fmt: skip
    """Hamilton product a ⊗ b."""
    return (
        aw * bw - ax * bx - ay * by - az * bz,
        aw * bx + ax * bw + ay * bz - az * by,
        aw * by - ax * bz + ay * bw + az * bx,
        aw * bz + ax * by - ay * bx + az * bw,
    )


@njit(cache=True, inline="always")
def quat_exp(rx: float, ry: float, rz: float) -> tuple:
    """Unit quaternion of the rotation vector ``(rx, ry, rz)`` [rad]."""
    th = math.sqrt(rx * rx + ry * ry + rz * rz)
    if th < _SMALL_ANGLE:
        k = 0.5 - th * th / 48.0
        return (1.0 - th * th / 8.0, k * rx, k * ry, k * rz)
    k = math.sin(0.5 * th) / th
    return (math.cos(0.5 * th), k * rx, k * ry, k * rz)


@njit(cache=True, inline="always")
def quat_log(w: float, x: float, y: float, z: float) -> tuple:
    """Rotation vector [rad] of a quaternion (shortest rotation, angle in [0, π])."""
    n = math.sqrt(w * w + x * x + y * y + z * z)
    w, x, y, z = w / n, x / n, y / n, z / n
    if w < 0.0:
        w, x, y, z = -w, -x, -y, -z
    s = math.sqrt(x * x + y * y + z * z)
    if s < _SMALL_ANGLE:
        k = 2.0 / w * (1.0 - s * s / (3.0 * w * w))
    else:
        k = 2.0 * math.atan2(s, w) / s
    return (k * x, k * y, k * z)


@njit(cache=True, inline="always")
def jr_inv_t(tx: float, ty: float, tz: float, fx: float, fy: float, fz: float) -> tuple:
    """``J_r⁻ᵀ(θ) f``: maps a gradient with respect to the rotation vector θ to a moment about
    the body's own axes (``J_r`` is the right Jacobian of SO(3), ``θ̇ = J_r⁻¹ ω_body``)."""
    th2 = tx * tx + ty * ty + tz * tz
    th = math.sqrt(th2)
    if th < _SMALL_ANGLE:
        b = 1.0 / 12.0 + th2 / 720.0
    else:
        b = 1.0 / th2 - (1.0 + math.cos(th)) / (2.0 * th * math.sin(th))
    # θ×f and θ×(θ×f)
    cx, cy, cz = ty * fz - tz * fy, tz * fx - tx * fz, tx * fy - ty * fx
    ccx, ccy, ccz = ty * cz - tz * cy, tz * cx - tx * cz, tx * cy - ty * cx
    return (fx - 0.5 * cx + b * ccx, fy - 0.5 * cy + b * ccy, fz - 0.5 * cz + b * ccz)


@njit(cache=True, inline="always")
def mul33(a: tuple, b: tuple) -> tuple:
    """Product of two 3x3 matrices given as row-major 9-tuples."""
    return (
        a[0] * b[0] + a[1] * b[3] + a[2] * b[6],
        a[0] * b[1] + a[1] * b[4] + a[2] * b[7],
        a[0] * b[2] + a[1] * b[5] + a[2] * b[8],
        a[3] * b[0] + a[4] * b[3] + a[5] * b[6],
        a[3] * b[1] + a[4] * b[4] + a[5] * b[7],
        a[3] * b[2] + a[4] * b[5] + a[5] * b[8],
        a[6] * b[0] + a[7] * b[3] + a[8] * b[6],
        a[6] * b[1] + a[7] * b[4] + a[8] * b[7],
        a[6] * b[2] + a[7] * b[5] + a[8] * b[8],
    )


@njit(cache=True, inline="always")
def mul33v(a: tuple, x: float, y: float, z: float) -> tuple:
    """Matrix (9-tuple) times vector."""
    return (
        a[0] * x + a[1] * y + a[2] * z,
        a[3] * x + a[4] * y + a[5] * z,
        a[6] * x + a[7] * y + a[8] * z,
    )


@njit(cache=True, inline="always")
def cross(ax: float, ay: float, az: float, bx: float, by: float, bz: float) -> tuple:
    """a × b."""
    return (ay * bz - az * by, az * bx - ax * bz, ax * by - ay * bx)
