$ caption: Lag damping of the baseline soft-in-plane hingeless blade against advance ratio (C_W = 0.005, propulsive trim; validation case dynamic_inflow_lag_sweep): without inflow states, with the three Pitt-Peters states and with the ten Peters-He states (harmonics 0..3, shapes to r^3), single-blade cyclic closure. The trim is the same with both models (the steady Pitt-Peters inflow); only the Floquet analysis carries the states.
$ Figure specification (doc/figures.md). It reads the results the validation case
$ keeps in build/validation/results, and needs --results-dir (the RESULTS cards give
$ bare file names, as in rigid_flap_damping.spec):
$   imra plot plots/dynamic_inflow_lag.spec --results-dir build/validation/results
$       KIND    FILE    WIDTH   HEIGHT  SELECT  MODE
FIGURE  DAMPING                                 LAG1
RESULTS, sweep_none.json, no inflow states
RESULTS, sweep_pitt.json, Pitt-Peters
RESULTS, sweep_peters.json, Peters-He   10 states
ENDDATA
