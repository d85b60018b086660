# Dynamics tests (issue 3).
