"""The seed notebook's double pendulum, derived exactly as the notebook does it.

sympy.physics.mechanics, Kane's method: frames A and B rotated by θa, θb about z, points
a, p, b, the link ends a′ and b′, two rigid bodies, gravity (g_x, g_y) on both CGs.
The one departure is `RigidBody` in place of the notebook's `Body`, which sympy 1.13+
deprecates; the bodies, their mass centres, frames and central inertias are the same.
"""

from functools import lru_cache

import numpy as np
from sympy import Matrix, lambdify, symbols
from sympy.physics.mechanics import (
    KanesMethod,
    Point,
    ReferenceFrame,
    RigidBody,
    dynamicsymbols,
    inertia,
)

# The seed's `constants`, by the names our parameter files use.
SEED_PARAMS = {
    "l_a": 0.2,
    "l_b": 0.15,
    "m_a": 0.1,
    "m_b": 0.1,
    "I_a": 5e-6,
    "I_b": 5e-6,
    "x_a": 0.1,
    "x_b": 0.075,
    "x_p": 0.2,
    "g_x": 0.0,
    "g_y": -9.8,
}
PARAM_NAMES = list(SEED_PARAMS)
SEED_STATE = [float(np.deg2rad(44)), float(np.deg2rad(44)), 0.0, 0.0]
SEED_DURATION = 1.75


@lru_cache(maxsize=1)
def derive():
    """Returns lambdified (mass_matrix_full, forcing_full, energy, ends), each f(*params, *state)."""
    q = dynamicsymbols(r"\theta_a \theta_b")
    u = dynamicsymbols(r"\omega_a \omega_b")
    la, lb = symbols("l_a l_b")
    ma, mb = symbols("m_a m_b")
    Ia, Ib = symbols("I_a I_b")
    xa, xb, xp = symbols("x_a x_b x_p")
    gx, gy = symbols("g_x g_y")
    constants = [la, lb, ma, mb, Ia, Ib, xa, xb, xp, gx, gy]

    kd = [speed - coord.diff() for coord, speed in zip(q, u)]
    inertial = ReferenceFrame("N")
    inner_frame = inertial.orientnew("A", "axis", [q[0], inertial.z])
    inner_frame.set_ang_vel(inertial, u[0] * inertial.z)
    outer_frame = inertial.orientnew("B", "axis", [q[1], inertial.z])
    outer_frame.set_ang_vel(inertial, u[1] * inertial.z)

    origin = Point("O")
    origin.set_vel(inertial, 0)
    inner_cg = origin.locatenew("a", xa * inner_frame.x)
    inner_cg.v2pt_theory(origin, inertial, inner_frame)
    outer_pivot = origin.locatenew("p", xp * inner_frame.x)
    outer_pivot.v2pt_theory(origin, inertial, inner_frame)
    outer_cg = outer_pivot.locatenew("b", xb * outer_frame.x)
    outer_cg.v2pt_theory(outer_pivot, inertial, outer_frame)
    inner_end = inner_cg.locatenew("a'", 0.5 * la * inner_frame.x)
    outer_end = outer_cg.locatenew("b'", 0.5 * lb * outer_frame.x)

    inner_body = RigidBody("A", inner_cg, inner_frame, ma, (inertia(inner_frame, 0, 0, Ia), inner_cg))
    outer_body = RigidBody("B", outer_cg, outer_frame, mb, (inertia(outer_frame, 0, 0, Ib), outer_cg))
    bodies = [inner_body, outer_body]
    gvector = gx * inertial.x + gy * inertial.y
    loads = [(inner_cg, ma * gvector), (outer_cg, mb * gvector)]

    kane = KanesMethod(inertial, q_ind=q, u_ind=u, kd_eqs=kd)
    kane.kanes_equations(bodies, loads)

    # V = −(m_a g·r_a + m_b g·r_b), T from the bodies: E as the CLI prints it.
    kinetic = inner_body.kinetic_energy(inertial) + outer_body.kinetic_energy(inertial)
    potential = -(ma * gvector.dot(inner_cg.pos_from(origin)) + mb * gvector.dot(outer_cg.pos_from(origin)))
    ends = Matrix(
        [
            *inner_end.pos_from(origin).to_matrix(inertial)[:2],
            *outer_end.pos_from(origin).to_matrix(inertial)[:2],
        ]
    )

    args = constants + q + u
    mass = lambdify(args, kane.mass_matrix_full, "numpy")
    forcing = lambdify(args, kane.forcing_full, "numpy")
    energy = lambdify(args, kinetic + potential, "numpy")
    end_positions = lambdify(args, ends, "numpy")
    return mass, forcing, energy, end_positions


def evaluate(params, state):
    """Mass matrix, forcing, energy and ends at one state, as plain floats."""
    mass, forcing, energy, ends = derive()
    args = [params[name] for name in PARAM_NAMES] + list(state)
    return (
        np.asarray(mass(*args), dtype=float),
        np.asarray(forcing(*args), dtype=float).flatten(),
        float(energy(*args)),
        np.asarray(ends(*args), dtype=float).flatten(),
    )


def ode_function(params):
    """The seed's `ode(t, x)`: numpy.linalg.solve of the lambdified M and F."""
    mass, forcing, _, _ = derive()
    values = [params[name] for name in PARAM_NAMES]

    def ode(t, x):
        return np.linalg.solve(mass(*values, *x), np.asarray(forcing(*values, *x), dtype=float).flatten())

    return ode
