"""Synthetic truth (truckdyn.fit.synthetic): the hidden vehicle's values come back from a
noisy record, each within 2 standard errors and 5 %; a value the record cannot see is
flagged unidentifiable."""

from __future__ import annotations

import pytest

from truckdyn.fit import synthetic as s
from truckdyn.fit.identify import Case, fit


@pytest.mark.slow
def test_recovers_the_hidden_vehicle_and_flags_what_it_cannot_see():
    case = Case(s.manoeuvre(), s.measurement())
    out = fit(s.VEHICLE, [case], [*s.PARAMETERS, s.UNSEEN], list(s.NOISE), s.NOISE)
    print("\n" + out.table())
    for k, p in enumerate(s.PARAMETERS):
        truth, value, se = s.TRUTH[p.path], out.value[k], out.std_error[k]
        print(f"{p.path}: truth {truth:.6g} fitted {value:.6g} ± {se:.3g}")
        assert abs(value - truth) <= 2.0 * se, p.path
        assert abs(value - truth) <= 0.05 * truth, p.path
        assert p.path not in out.unidentifiable
    assert s.UNSEEN.path in out.unidentifiable
    assert out.cost_final < out.cost_initial
    assert 0.8 < out.misfit < 1.25  # the residuals are the filtered noise


@pytest.mark.slow
def test_a_fit_that_leaves_values_out_is_told_it_misses_the_record():
    """Only the CG height fitted, GJ and cab roll stiffness left wrong: the CG height comes
    out biased with a small standard error, and the misfit says why not to trust it."""
    case = Case(s.manoeuvre(), s.measurement())
    out = fit(s.VEHICLE, [case], s.PARAMETERS[:1], list(s.NOISE), s.NOISE)
    print(
        f"\nCG height alone: {out.value[0]:.4f} ± {out.std_error[0]:.2g} m, misfit {out.misfit:.3g}"
    )
    assert abs(out.value[0] - s.TRUTH[s.PARAMETERS[0].path]) > 5.0 * out.std_error[0]
    assert out.misfit > 2.0


@pytest.mark.slow
def test_the_noise_estimate_finds_the_added_noise():
    """Second differences of the record: the rms added, to the estimate's scatter (about 2 %
    from 1750 samples), plus what the signal's own second differences add at 250 Hz (never
    less: they are independent of the noise; 6 % on the tractor frame's roll rate)."""
    from truckdyn.fit.identify import noise_rms

    m = s.measurement()
    for c, rms in s.NOISE.items():
        assert 0.95 * rms <= noise_rms(m, c) <= 1.10 * rms, c
