"""Which world gives the paper's numbers: history matching of the invented parameters (``jattn calibrate``)."""
