"""DAIDALUS-style guidance bands: the solver, its parameters, the kinematic and altitude dimensions, the compiled searches and loops, hysteresis, colours and the last time to manoeuvre."""
