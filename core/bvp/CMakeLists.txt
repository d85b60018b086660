# Two-point boundary value problem solvers (collocation, shooting).
