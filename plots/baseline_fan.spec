$ caption: Fan diagram of the baseline soft-in-plane hingeless blade (decks/baseline.deck): rotating frequencies of the modal basis against rotor speed, with the n/rev lines and the nominal speed.
$ Figure specification (doc/figures.md): imra plot plots/baseline_fan.spec [-o OUTDIR]
$ draws it from the results of `imra run decks/baseline.deck -o out` (make run); the
$ validation report reads the results the regression case baseline_deck keeps (--results-dir).
$       KIND    FILE    WIDTH   HEIGHT  SELECT
FIGURE  FAN
RESULTS, ../out/baseline.json
ENDDATA
