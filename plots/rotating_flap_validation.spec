$ caption: Uniform rotating cantilever, flap: IMRA's frequencies (lines) against the published values of Wright et al. (1982) (markers), with the deviation and the tolerance band of the validation case rotating_flap_uniform.
$ Figure specification (doc/figures.md). The results are those the validation case
$ keeps (build/validation/results/rotating.json); or: imra run
$ validation/cases/rotating_flap_uniform/rotating.deck -o DIR, then
$ imra plot plots/rotating_flap_validation.spec --results-dir DIR -o DIR.
$ In that NONDIM deck (EI = m = L = 1) the speed ratio is Omega-bar and the
$ frequency per rev is lambda of the table.
FIGURE  VALID
RESULTS, ../build/validation/results/rotating.json
VALCASE, ../validation/cases/rotating_flap_uniform, ../reference
REFLAB, Wright et al. (1982)
XLABEL, Rotation parameter \Omega(mL^4/EI)^{1/2}
YLABEL, Flap frequency \lambda = \omega(mL^4/EI)^{1/2}
ENDDATA
