"""Control: model predictive control of arms (:mod:`~kinopt.control.mpc`) and of whole robots
through their task stacks (:mod:`~kinopt.control.mpc_stack`), and the closed-loop simulation
that runs either against scripted targets (:mod:`~kinopt.control.simulation`)."""
