$ caption: Shear stress-strain laws of Example II (Celi 1992, Fig. 3): the linear law tau = gamma/S1 and the tabulated Hahn-Tsai law of decks/shear_law_table.dat, up to 1 % engineering shear strain.
$ Figure specification (doc/figures.md): imra plot plots/shear_law.spec [-o OUTDIR]
$ (no results file needed).
FIGURE  STRESS
$         FILE                           S1 (1/psi)  GMAX
SHEAR,   ../decks/shear_law_table.dat, 1.25E-6,    0.01
ENDDATA
