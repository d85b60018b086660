# BVP solver tests.
