"""Malformed chassis cases: whatever is wrong, only a SpecError naming the file comes out."""

import copy

import numpy as np
import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from truckdyn.chassis.case import load_case
from truckdyn.chassis.values import BeamSolveError
from truckdyn.describe.files import SpecError

BASE = yaml.safe_load("""
schema_version: 1
chassis: {length: 13.6, segments: 20, EI_vertical: 20000000.0, EI_lateral: 60000000.0,
          GJ: 200000.0, mass_per_length: 100.0, neutral_axis_height: 0.5}
gravity: 9.81
loads:
  - {kind: point, x: 5.0, fz: -10000.0, z: 1.0}
  - {kind: uniform, x_start: 0.0, x_end: 13.6, qz: -2000.0}
supports:
  - {x: 0.5, kz: rigid, ky: rigid, k_roll: 1000000.0}
  - {x: 12.0, kz: 3000000.0, ky: rigid}
""")

values = st.one_of(
    st.none(),
    st.booleans(),
    st.integers(-(10**6), 10**6),
    st.floats(allow_nan=True, allow_infinity=True),
    st.text(max_size=8),
    st.lists(st.floats(-1e3, 1e3), max_size=3),
    st.lists(st.lists(st.floats(-20, 20), min_size=2, max_size=2), max_size=3),
    st.dictionaries(st.text(max_size=4), st.integers(), max_size=2),
)


@pytest.mark.filterwarnings("error::RuntimeWarning")  # an overflow must be caught, not warned
@settings(
    max_examples=150, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture]
)
@given(data=st.data())
def test_mutated_cases_fail_only_with_spec_errors(tmp_path_factory, key_paths, data):
    all_paths = [p for p in key_paths(BASE) if p]
    mutations = data.draw(
        st.lists(
            st.tuples(st.sampled_from(all_paths), values, st.booleans()), min_size=1, max_size=3
        )
    )
    case = copy.deepcopy(BASE)
    for path, value, delete in mutations:
        node = case
        try:
            for part in path[:-1]:
                node = node[part]
            if delete:
                del node[path[-1]]
            else:
                node[path[-1]] = value
        except (KeyError, IndexError, TypeError):
            continue
    path = tmp_path_factory.mktemp("fuzz") / "mutant.yaml"
    path.write_text(yaml.safe_dump(case))
    try:
        chassis, loads, options = load_case(path)
    except SpecError as err:
        assert str(err).startswith(str(path))
        return
    try:
        d = chassis.solve(loads, **options)
    except BeamSolveError:
        return  # a valid case that cannot be solved (e.g. unstable in roll): said in words
    assert all(np.all(np.isfinite(v)) for v in (d.vertical_deflection, d.twist, d.torque))
