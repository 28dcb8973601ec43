$ caption: Dynamic stall of a pitching airfoil: the Leishman-Beddoes model (doc/theory/unsteady-airfoil.md) on the synthetic NACA 0012-like table, alpha = 10 +- 10 deg at k = 0.1, M = 0.3, beside the static curves.
$       KIND    FILE    WIDTH   HEIGHT
FIGURE  STALL
STALLPT, ../decks/airfoils/synthetic0012.c81, 0.3, 10.0, 10.0, 0.1
ENDDATA
