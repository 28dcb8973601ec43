$ caption: Coupled rotating mode shapes of the baseline blade (modal basis, zero collective): lag v, flap w and torsion phi against x/R, each mode scaled to max(|v|, |w|, |phi|) = 1.
$ Figure specification (doc/figures.md): imra plot plots/baseline_modes.spec [-o OUTDIR]
$ draws it from the results of `imra run decks/baseline.deck -o out` (make run).
$       KIND    FILE    WIDTH   HEIGHT  SELECT
FIGURE  MODES
RESULTS, ../out/baseline.json
ENDDATA
