$ caption: Fig. 6 redrawn: second lag Re eta against mu, composite box, Lambda = -30, 0, +30 deg, without (L..) and with (L..W) warping (decks/paper/example4_warping.deck). The paper's figure is missing; its Lambda = 0 curve passes through Table 1's second lag values (tabulated beside the figure).
$       KIND    FILE    WIDTH   HEIGHT  SELECT  MODE
FIGURE  DAMPING                                 LAG2
RESULTS, example4_warping.json
ENDDATA
