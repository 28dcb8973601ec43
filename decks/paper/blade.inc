$ The baseline soft-in-plane hingeless blade of the seed paper, nondimensional
$ (R = Omega = m0 = 1): the values decks/baseline.deck reaches after its TUNE
$ cards (rotating 0.73 lag, 1.12 flap, 3.17 torsion per rev at zero collective;
$ Lock number 5.5, sigma = 0.07, 4 blades; doc/baseline-blade.md). Shared by
$ the four example decks of this folder.
UNITS, NONDIM
ROTOR, 4, 1.0, 1.0, 0.0, 0.0, 5.305168906
BLSTA, 0.0, 1.0, 0.009963734922, 0.03001056074, 0.002292111211, , 0.0, 0.025
+, 0.0, 0.0, 0.055, 0.0
BLSTA, 1.0, 1.0, 0.009963734922, 0.03001056074, 0.002292111211, , 0.0, 0.025
+, 0.0, 0.0, 0.055, 0.0
AERO, 6.283185, 0.01, 0.0
MESH, 10
$ The paper's modal basis: 2 lag, 3 flap, 1 torsion mode, at zero collective.
MODES, 2, 3, 1, 0.0, 10
$ Propulsive trim in level flight, C_W = 0.005, f/A = 0.01, c.g. 0.2 R below the hub.
TRIM, PROPUL, , UNIFORM, 0.01, 0.0, 0.2
PERIOD, QL, 6, 72, 1.0E-8
FLOQUET
