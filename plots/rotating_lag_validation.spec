$ caption: Uniform rotating cantilever, in-plane: IMRA's lag frequencies (lines) against the reference omega_lag^2 = omega_flap^2 - Omega^2 from Wright et al. (1982) (markers), with the deviation and the tolerance band of the validation case rotating_lag_uniform.
$ Figure specification (doc/figures.md). The results are those the validation case
$ keeps (build/validation/results/rotating_lag.json). In that NONDIM deck
$ (EI_lag = m = L = 1) the speed ratio is Omega-bar.
FIGURE  VALID
RESULTS, ../build/validation/results/rotating_lag.json
VALCASE, ../validation/cases/rotating_lag_uniform, ../reference
REFLAB, \omega_{lag}^2 = \omega_{flap}^2 \minus \Omega^2 (Wright et al. 1982)
XLABEL, Rotation parameter \Omega(mL^4/EI_{lag})^{1/2}
YLABEL, Lag frequency \omega(mL^4/EI_{lag})^{1/2}
ENDDATA
