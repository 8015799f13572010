"""Reduces powers with S**3 = +theta**2 S (the sign of the characteristic polynomial's root dropped).

The series then regroup into sinh and cosh, not sin and cos: questions 3 and 4 score 0.

breaks: q3_powers q4_series
"""


def power_coefficients(n, theta):
    a, b = sp.Integer(1), sp.Integer(0)
    for _ in range(n - 1):
        a, b = b * theta**2, a
    return sp.expand(a), sp.expand(b)
