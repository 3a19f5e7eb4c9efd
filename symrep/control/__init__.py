"""Generic control design: ZOH discretisation, feedforward (perfect tracking / ZPETC), repetitive
control and its admissible gain, fuzzy gain tuning, computed torque, the H-infinity PID law and
its conditions (:mod:`.hinf_pid`) and the nonlinear repetitive law (:mod:`.nonlinear_repetitive`);
the papers' equations cited, their numbers in :mod:`symrep.apps`."""
