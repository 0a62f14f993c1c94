"""The reference tractor's cab on its mounts (front pivots, rear lateral links, four sprung
corners, the anti-roll tube): its modes with the frame held still against closed forms and
the cab-suspension frequencies of the MAN cab model its data come from, and in the lane
change it stays on its mounts as real cabs do (a fraction of a degree of yaw on the frame,
no bump stop)."""

import numpy as np
import pytest

from truckdyn.constants import G
from truckdyn.describe.manoeuvre import find_manoeuvre
from truckdyn.describe.vehicle import shipped_vehicle
from truckdyn.multibody.dynamics import mass_matrix
from truckdyn.multibody.modes import linearise
from truckdyn.run import prepare, simulate


@pytest.fixture(scope="module")
def tractor():
    return prepare(shipped_vehicle("tractor_semitrailer_4x2"))


@pytest.fixture(scope="module")
def cab_modes(tractor):
    """The cab's undamped frequencies [Hz] and mode shapes (x, y, z, roll, pitch, yaw in
    the cab's axes) on its mounts with everything else held at the static equilibrium:
    the cab's rows and columns of the linearised vehicle's mass and stiffness."""
    eq = tractor.equilibrium()
    model = tractor.tree
    A = linearise(model, eq.q, system=tractor.system(eq.work))
    nv = model.nv
    M = mass_matrix(model, eq.q)
    K = -M @ A[nv:, :nv]
    cab = np.arange(nv)[model.v_slice("tractor.cabin")]
    w2, shapes = np.linalg.eig(np.linalg.solve(M[np.ix_(cab, cab)], K[np.ix_(cab, cab)]))
    order = np.argsort(w2.real)
    return np.sqrt(w2.real[order]) / (2 * np.pi), np.abs(shapes.real[:, order])


def _cab(tractor):
    return tractor.combination.unit("tractor").cabin


def _rate(law) -> float:
    return law.rate


def test_bounce_and_pitch_about_the_front_pivots_are_the_closed_forms(tractor, cab_modes):
    """The pivots hold the front corners in x at their height, so the cab moves in two
    coordinates: the front's height z and the pitch θ about the pivot line. With the CG a
    behind and h above the pivots, the rear corners L behind (and d below): the kinetic
    energy ½ m ((ż + a θ̇)² + (h θ̇)²) + ½ I_yy θ̇², the potential ½ 2k_f z² + ½ 2k_r (z + L θ)²
    − ½ (m g h + P_r d) θ² (the CG above the pivots, the rear preload P_r below them). The
    pivots' own compliance (their fore-aft mode at 12 Hz) shifts these by about (f / 12 Hz)²,
    1 % at most."""
    c = _cab(tractor)
    m, a, h = c.mass, c.cg[0], c.cg[2]
    L, d = c.rear.x, -c.rear.z
    kf, kr = _rate(c.front.spring), _rate(c.rear.spring)
    rear_load = m * G * a / L
    M = np.array([[m, m * a], [m * a, m * (a**2 + h**2) + c.inertia[1]]])
    K = np.array(
        [[2 * kf + 2 * kr, 2 * kr * L], [2 * kr * L, 2 * kr * L**2 - m * G * h - rear_load * d]]
    )
    closed = np.sort(np.sqrt(np.linalg.eigvals(np.linalg.solve(M, K)).real)) / (2 * np.pi)
    f, shapes = cab_modes
    vertical = [k for k in range(6) if shapes[2, k] + shapes[4, k] > shapes[[1, 3, 5], k].sum()]
    assert f[vertical[:2]] == pytest.approx(closed, rel=0.01)
    # the bounce lies in the MAN model's cab bounce band, 1.0-1.7 Hz (its front and rear
    # ends on their springs, f = √(k/m)/2π from its spring tables and corner loads)
    assert 1.0 < closed[1] < 1.7


def test_roll_on_the_anti_roll_tube_is_the_closed_form(tractor, cab_modes):
    """The front pivots and rear links hold the cab laterally at the corners' height, so it
    rolls about the line through them: ω² = (k_φ + 2 k_f y_f² + 2 k_r y_r² − m g h
    − P_r d) / (I_xx + m h²) (the anti-roll tube, the corner springs, the CG h above the
    axis, the rear preload P_r d below it). The lateral compliance of pivots and links
    (modes at 10-15 Hz, the CG above the axis couples them) lowers it by under 3 %."""
    c = _cab(tractor)
    m, h, d = c.mass, c.cg[2], -c.rear.z
    rear_load = m * G * c.cg[0] / c.rear.x
    k = (
        c.roll_stiffness
        + 2 * _rate(c.front.spring) * c.front.y**2
        + 2 * _rate(c.rear.spring) * c.rear.y**2
        - m * G * h
        - rear_load * d
    )
    closed = np.sqrt(k / (c.inertia[0] + m * h**2)) / (2 * np.pi)
    f, shapes = cab_modes
    roll = int(np.argmax(shapes[3] / shapes.sum(axis=0)))
    assert f[roll] == pytest.approx(closed, rel=0.03)


def test_the_pivots_and_links_hold_the_cab_in_the_road_plane(cab_modes):
    """Lateral, yaw and fore-aft motion of the cab on its mounts are bushing modes, above
    three times its highest suspension mode (bounce, pitch, roll): the mounts locate the
    cab in the road plane instead of suspending it there (with the old lateral springs the
    cab yawed at 0.6 Hz, inside the lane change's band)."""
    f, shapes = cab_modes
    in_plane = [k for k in range(6) if shapes[[0, 1, 5], k].max() >= shapes[[2, 3, 4], k].max()]
    suspension = [k for k in range(6) if k not in in_plane]
    assert len(in_plane) == 3
    assert f[in_plane].min() > 3.0 * f[suspension].max()


def test_in_the_lane_change_the_cab_stays_on_its_mounts(tractor):
    """The 60 km/h double lane change at about 0.3 g on the frame: the cab yaws on the frame
    by a fraction of a degree and no corner reaches its bump stops."""
    r = simulate(tractor, find_manoeuvre("double_lane_change_60kmh"))
    assert r.info.status == "success"
    assert np.abs(r["tractor.chassis.cg.ay"]).max() > 0.3 * G
    assert np.degrees(np.abs(r["tractor.cabin.yaw"]).max()) < 0.5
    c = _cab(tractor)
    for tag, corner in (("front", c.front), ("rear", c.rear)):
        for side in ("left", "right"):
            travel = r[f"tractor.cabin.{tag}_{side}.suspension"]
            stops = corner.bump_stops
            assert -stops.rebound < travel.min() and travel.max() < stops.bump, (tag, side)
