# Rigid-body dynamics templated on the scalar (issue 3).
