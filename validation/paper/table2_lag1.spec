$ caption: Example II: first lag Re eta against mu with the linear and the tabulated nonlinear shear law (decks/paper/example2_shear_law.deck).
$       KIND    FILE    WIDTH   HEIGHT  SELECT  MODE
FIGURE  DAMPING                                 LAG1
RESULTS, example2_shear_law.json
ENDDATA
