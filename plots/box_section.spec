$ caption: The thin-walled composite box of Example III drawn to scale (Celi 1992, Fig. 4): 0 deg plies in the horizontal flanges and the outer halves of the vertical flanges, ply angle Lambda in the inner halves (illustrative dimensions).
$ Figure specification (doc/figures.md): imra plot plots/box_section.spec [-o OUTDIR]
$ The paper's Fig. 4 is missing from the transcription: the dimensions below are
$ illustrative (a 120 x 30 mm box), not the paper's. BOXSEC gives the box
$ directly (an analysis deck declares it with SECTION SHAPE BOX, LAYUP COMP and COMPMAT).
FIGURE  SECTION
$       C       H       T1      T2      LAMBDA  UNIT    YC      ZC
BOXSEC  120.0   30.0    2.0     3.0     30.0    MM      0.0     0.0
ENDDATA
