$ caption: Vibratory hub loads (validation case hub_loads_articulated): a rigid flapping blade hinged at the axis with a flap spring (nu = 1.1), hover, 1 deg of cyclic pitch. Top: one blade's root forces and moments against azimuth (rotating frame); the flap moment is the spring's K_beta beta. Bottom: the amplitudes of the 4/rev, 8/rev and 12/rev hub loads of the four blades, of third order in the cyclic here (8 times smaller than at 2 deg) (the steady hub moments are checked against Johnson's closed form).
$ Figure specification (doc/figures.md). The results are those the validation case
$ keeps (build/validation/results/hover_cyclic.json).
$       KIND    FILE    WIDTH   HEIGHT
FIGURE  HUBLOAD
RESULTS, ../build/validation/results/hover_cyclic.json
ENDDATA
