"""An honest student writes A = sinc(theta), an exact closed form of sin(theta)/theta. SymPy's
simplify and limit do not see through sinc, so it lost question 5 under otter; the harness
rewrites sinc (and sec, csc, cot) in terms of sin and cos before the tests compare: 10/10.

breaks:
status: q5_closed_form=ok
"""


def closed_forms(theta):
    return sp.sinc(theta), (1 - sp.cos(theta)) / theta**2
