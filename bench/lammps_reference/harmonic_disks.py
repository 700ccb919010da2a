# jamscope's harmonic contact for LAMMPS `pair_style python`:
#   U = (eps/2) (1 - r/s)^2 for r < s, s = (s_i + s_j)/2, eps = 1 (engine/potentials.hpp, Harmonic).
# LAMMPS (Debian 12's 20220106 build) has no pair style with exactly this form: harmonic/cut is
# not in it, pair table interpolates, granular has no energy. The arithmetic follows
# engine/energy_model.cpp (d = 1 - r/s with a stored 1/s), so forces agree to rounding.
#   pair_style python 1.4
#   pair_coeff * * harmonic_disks.HarmonicDisks S L     (type 1 small, diameter 1; type 2 large, 1.4)
from math import sqrt

DIAMETERS = {"S": 1.0, "L": 1.4}


class HarmonicDisks:
    def __init__(self):
        self.pmap = {}
        self.units = "lj"
        self.inv_s = {}

    # The two hooks pair_style python calls besides compute_force / compute_energy.
    def map_coeff(self, name, ltype):
        self.pmap[ltype] = name
        self.inv_s.clear()

    def check_units(self, units):
        if units != self.units:
            raise Exception("harmonic_disks: units %s, expected lj" % units)

    def _inv_s(self, itype, jtype):
        key = (itype, jtype)
        v = self.inv_s.get(key)
        if v is None:
            s = 0.5 * (DIAMETERS[self.pmap[itype]] + DIAMETERS[self.pmap[jtype]])
            v = self.inv_s[key] = 1.0 / s
        return v

    def compute_force(self, rsq, itype, jtype):
        # -U'(r)/r (LAMMPS multiplies by the separation vector)
        inv_s = self._inv_s(itype, jtype)
        r = sqrt(rsq)
        d = 1.0 - r * inv_s
        if d <= 0.0:
            return 0.0
        return d * inv_s / r

    def compute_energy(self, rsq, itype, jtype):
        inv_s = self._inv_s(itype, jtype)
        d = 1.0 - sqrt(rsq) * inv_s
        if d <= 0.0:
            return 0.0
        return 0.5 * d * d
