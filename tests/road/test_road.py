"""Roads: heights and slopes by hand, grade and crossfall signs, friction tables, the compiled
look-up against a NumPy reference, ISO 8608 spectra and seeds, and bad road files."""

import numpy as np
import pytest
from scipy.signal import welch

from truckdyn.describe.files import SpecError
from truckdyn.describe.road import ISO8608_CLASSES
from truckdyn.road import Road, build_road, load_road, road_point
from truckdyn.road.iso8608 import band_variance, displacement_psd


def road(**keys):
    return build_road(Road.model_validate(keys))


BUMP = {
    "kind": "trapezium",
    "side": "right",
    "x_start": 20.0,
    "ramp_up": 0.5,
    "plateau": 1.0,
    "ramp_down": 0.25,
    "height": 0.06,
}


@pytest.mark.parametrize(
    ("x", "z", "slope"),
    [
        (19.0, 0.0, 0.0),
        (20.25, 0.03, 0.12),
        (21.0, 0.06, 0.0),
        (21.625, 0.03, -0.24),
        (22.0, 0.0, 0.0),
    ],
)
def test_trapezium_under_the_right_track(x, z, slope):
    r = road(profiles=[BUMP])
    assert road_point(r, x, -1.0)[:2] == pytest.approx((z, slope), abs=1e-12)
    assert road_point(r, x, -3.0)[:2] == pytest.approx((z, slope), abs=1e-12)  # outside: held
    assert road_point(r, x, 1.0)[:3] == pytest.approx((0.0, 0.0, 0.0), abs=1e-12)
    # between the tracks: linear in y, so half way at the centre and dz/dy = -z_R / (2 track_y)
    assert road_point(r, x, 0.0)[:3] == pytest.approx((z / 2, slope / 2, -z / 2), abs=1e-12)


def test_wider_tracks_and_a_table_under_both():
    r = road(
        track_y=0.9,
        profiles=[
            {"kind": "table", "side": "both", "points": [[0.0, 0.0], [10.0, 0.2], [20.0, 0.1]]}
        ],
    )
    for y in (-2.0, -0.9, 0.0, 0.45, 0.9, 2.0):
        assert road_point(r, 5.0, y)[:3] == pytest.approx((0.1, 0.02, 0.0))
        assert road_point(r, 25.0, y)[:2] == pytest.approx((0.1, 0.0))  # end value held
    r2 = road(track_y=0.9, profiles=[{"kind": "table", "side": "left", "points": [[0, 0.18]]}])
    assert road_point(r2, 3.0, 0.45)[0] == pytest.approx(0.75 * 0.18)
    assert road_point(r2, 3.0, 0.45)[2] == pytest.approx(0.18 / 1.8)


def test_grade_rises_forward_and_crossfall_raises_the_left_side():
    r = road(grade=0.10, crossfall=0.03)
    z0 = road_point(r, 0.0, 0.0)[0]
    z, dz_dx, dz_dy, _ = road_point(r, 10.0, 0.0)
    assert (z - z0, dz_dx, dz_dy) == pytest.approx((1.0, 0.10, 0.03))
    assert road_point(r, 0.0, 2.0)[0] - road_point(r, 0.0, -2.0)[0] == pytest.approx(0.12)


def test_friction_per_track_with_a_step_and_a_ramp():
    r = road(
        friction={
            "left": 0.8,
            "right": [[0.0, 1.0], [50.0, 1.0], [50.0, 0.2], [60.0, 0.2], [70.0, 0.6]],
        }
    )
    mu = lambda x, y: road_point(r, x, y)[3]  # noqa: E731
    assert [mu(x, 0.3) for x in (-5.0, 49.0, 55.0)] == pytest.approx([0.8] * 3)
    assert [mu(x, -0.3) for x in (-5.0, 49.999, 50.0, 55.0, 65.0, 90.0)] == pytest.approx(
        [1.0, 1.0, 0.2, 0.2, 0.4, 0.6]
    )
    assert road_point(road(friction=0.5), 1.0, -1.0)[3] == 0.5
    assert road_point(road(), 1.0, 1.0)[3] == 1.0


def test_compiled_look_up_equals_a_numpy_reference():
    spec = Road.model_validate(
        {
            "track_y": 1.05,
            "grade": -0.02,
            "crossfall": 0.01,
            "profiles": [
                BUMP,
                {"kind": "table", "side": "left", "points": [[5, 0.0], [30, 0.1]]},
                {
                    "kind": "iso8608",
                    "road_class": "C",
                    "length": 200.0,
                    "seed": 7,
                    "x_start": -10.0,
                    "spacing": 0.1,
                },
            ],
            "friction": {"left": [[0.0, 0.9], [40.0, 0.5]], "right": 0.7},
        }
    )
    r = build_road(spec)
    x0, dx, grid = r.grid()
    xg = x0 + dx * np.arange(grid.shape[1])
    bump = np.array(spec.profiles[0].heights())
    rng = np.random.default_rng(1)
    for x, y in zip(rng.uniform(-30, 230, 400), rng.uniform(-2, 2, 400), strict=True):
        zl = np.interp(x, [5, 30], [0.0, 0.1]) + np.interp(x, xg, grid[0])
        zr = np.interp(x, bump[:, 0], bump[:, 1]) + np.interp(x, xg, grid[1])
        w = np.clip((y + 1.05) / 2.1, 0.0, 1.0)
        mu = np.interp(x, [0.0, 40.0], [0.9, 0.5]) if y >= 0 else 0.7
        expected = (zr + w * (zl - zr) - 0.02 * x + 0.01 * y, mu)
        z, _, _, m = road_point(r, x, y)
        assert (z, m) == pytest.approx(expected, abs=1e-12)
        # slopes: central differences away from breakpoints agree
        h = 1e-6
        dzx = (road_point(r, x + h, y)[0] - road_point(r, x - h, y)[0]) / (2 * h)
        if abs(dzx - road_point(r, x, y)[1]) > 1e-5:  # a kink within h: check one side
            assert road_point(r, x, y)[1] == pytest.approx(
                (road_point(r, x + h, y)[0] - z) / h, abs=1e-4
            )


def random_road(**keys):
    spec = {
        "kind": "iso8608",
        "length": 4000.0,
        "seed": 11,
        "band": [0.02, 4.0],
        "spacing": 0.05,
    } | keys
    return build_road(Road.model_validate({"profiles": [spec]})).grid()[2]


@pytest.mark.parametrize("road_class", ["B", "D"])
def test_iso8608_profile_has_the_class_spectrum(road_class):
    grid = random_road(road_class=road_class)
    gd0 = ISO8608_CLASSES[road_class]
    for z in grid:
        n, psd = welch(z, fs=1 / 0.05, nperseg=8192)
        inside = (n > 0.05) & (n < 3.5)
        ratio = psd[inside] / displacement_psd(n[inside], gd0)
        # octave bands of 20…650 Welch bins of 19 averaged segments each
        for lo in (0.05, 0.1, 0.2, 0.4, 0.8, 1.6):
            band = (n[inside] >= lo) & (n[inside] < 2 * lo)
            assert np.mean(ratio[band]) == pytest.approx(1.0, rel=0.08), lo
        # rms against the closed-form band integral of Gd
        assert np.std(z) == pytest.approx(np.sqrt(band_variance(gd0, (0.02, 4.0))), rel=0.01)


def test_class_given_by_gd_n0_and_waviness():
    z = random_road(gd_n0=1e-4, waviness=2.5)[0]
    n, psd = welch(z, fs=20.0, nperseg=8192)
    inside = (n > 0.1) & (n < 3.0)
    slope = np.polyfit(np.log(n[inside]), np.log(psd[inside]), 1)[0]
    assert slope == pytest.approx(-2.5, abs=0.1)
    assert np.std(z) == pytest.approx(np.sqrt(band_variance(1e-4, (0.02, 4.0), 2.5)), rel=0.03)


def test_same_seed_same_road_tracks_independent_or_identical():
    a, b = random_road(road_class="C"), random_road(road_class="C")
    assert np.array_equal(a, b)
    assert not np.allclose(a, random_road(road_class="C", seed=12))
    assert abs(np.corrcoef(a[0], a[1])[0, 1]) < 0.1
    same = random_road(road_class="C", tracks="identical")
    assert np.array_equal(same[0], same[1])
    left_only = random_road(road_class="C", side="left")
    assert np.array_equal(left_only[0], a[0]) and not left_only[1].any()


def write(tmp_path, name, text):
    path = tmp_path / name
    path.write_text(text)
    return path


def test_a_road_file_loads(tmp_path):
    path = write(
        tmp_path,
        "r.yaml",
        "schema_version: 1\ngrade: 0.05\nprofiles:\n"
        "  - {kind: iso8608, road_class: A, length: 100, seed: 1}\n",
    )
    r = build_road(load_road(path))
    assert road_point(r, 0.0, 0.0)[1] != 0.0


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("grade_pct: 5", r"r\.yaml: grade_pct: unknown key.*keys here are: .*grade"),
        (
            "profiles: [{kind: bump}]",
            r"profiles\[0\]\.kind: expected kind to be one of: table, "
            r"trapezium, iso8608",
        ),
        (
            "profiles: [{kind: iso8608, road_class: Z, length: 100, seed: 1}]",
            r"profiles\[0\]\.road_class: .*'A'",
        ),
        (
            "profiles: [{kind: iso8608, road_class: A, gd_n0: 1e-5, length: 100, seed: 1}]",
            r"profiles\[0\]: give exactly one of road_class",
        ),
        (
            "profiles: [{kind: iso8608, road_class: A, length: 100, seed: 1, spacing: 0.5}]",
            r"spacing 0.5 m cannot carry n_max 2.83",
        ),
        (
            "profiles: [{kind: table, side: left, points: [[0, 0], [0, 1]]}]",
            r"profiles\[0\]\.points: .*increase strictly; row 1",
        ),
        (
            "profiles: [{kind: trapezium, side: middle, x_start: 0, ramp_up: 1, plateau: 0, "
            "ramp_down: 1, height: 0.1}]",
            r"profiles\[0\]\.side: .*'left', 'right' or 'both'",
        ),
        ("friction: {left: [[0, 1], [10, -0.1]], right: 1}", r"friction\.left: .*row 1 has -0.1"),
        ("friction: {left: 1}", r"friction\.right: required key is missing"),
        ("crossfall: 2", r"crossfall: .*less than or equal to 1"),
    ],
)
def test_bad_road_files_name_file_and_key(tmp_path, text, message):
    path = write(tmp_path, "r.yaml", "schema_version: 1\n" + text + "\n")
    with pytest.raises(SpecError, match=message):
        load_road(path)
