"""Closed forms replaced by Taylor polynomials of degree 16: numerically right to ~1e-15 for small
theta, but not the closed forms (structural check) and wrong in the limit tests' series and rotation.

breaks: q5_closed_form
"""


def closed_forms(theta):
    A = sum((-1) ** k * theta ** (2 * k) / sp.factorial(2 * k + 1) for k in range(9))
    B = sum((-1) ** k * theta ** (2 * k) / sp.factorial(2 * k + 2) for k in range(9))
    return A, B
