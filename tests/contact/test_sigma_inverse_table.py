import math

import numpy as np

from skills.contact.sigma_inverse_table import SigmaInverseTable


def test_first_guess_is_already_within_the_solver_tolerance(params, ls):
    """The table inverts (2.53) to < 1e-6 in ln|c~|, so Newton only confirms it."""
    table = SigmaInverseTable(ls, params.gamma, 100.0)
    a = np.exp(np.linspace(math.log(1e-5), math.log(99.0), 3001))
    log_sigma = (params.gamma + 1) * np.log(np.abs(ls.ft_star(a))) - np.log(ls.tau_star(a))
    errors = [abs(table.log_c(s) - math.log(x)) for s, x in zip(log_sigma, a)]
    assert max(errors) < 1e-6


def test_outside_the_table_the_guess_stays_finite_and_ordered(params, ls):
    table = SigmaInverseTable(ls, params.gamma, 100.0)
    low, high = table.log_c(table.s_low - 50.0), table.log_c(table.s_high + 50.0)
    assert math.isfinite(low) and math.isfinite(high) and low < high
