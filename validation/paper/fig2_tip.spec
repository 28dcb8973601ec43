$ caption: Fig. 2 redrawn: tip response at mu = 0.4 of the semi-implicit and fully implicit structural operators (decks/paper/example1_kinematics.deck, last sweep point of each subcase). The paper's Fig. 2 is missing from the transcription and the text gives no values, so no paper points are overlaid.
$       KIND    FILE    WIDTH   HEIGHT  SELECT  MODE
FIGURE  TIPRESP
RESULTS, example1_kinematics.json
ENDDATA
