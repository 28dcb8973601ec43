$ caption: Fig. 6 redrawn: second lag Re eta against mu, composite box, Lambda = -30, 0, +30 deg, without (L..) and with (L..W) warping (decks/paper/example4_warping.deck). The paper's figure is missing from the scan; its only citable points are Table 1's fully implicit second lag exponents at mu = 0.1, 0.2, 0.3, which are the Lambda = 0 solid line's (at zero ply angle the composite blade is the baseline blade: Example III), drawn as black markers.
$       KIND    FILE    WIDTH   HEIGHT  SELECT  MODE
FIGURE  DAMPING                                 LAG2
RESULTS, example4_warping.json
REFPTS, ../../reference/paper/table1.csv, Celi 1992 Table 1 (fully implicit) on \Lambda = 0, 0.1, LAG2_MU0.1_FULL, 0.2, LAG2_MU0.2_FULL, 0.3, LAG2_MU0.3_FULL
ENDDATA
