# The main job (tools/run): the Fig. 2 scene's field as a match (match.yaml, docs/match.md). The
# own team's three robots, each on its own pipeline (the paper's, paper.yaml, with the striker's
# navigation, roles agreed over team communication, the match behaviour and the shared obstacle
# layer), against scripted walking opponents, with the GameController in the loop over UDP on
# loopback. The first robot of the scenario is the one the Evaluator scores: its summary.json has
# the paper's figures (ball validity, coverage, map, localization) beside the play metrics.
# paper.yaml is the paper's own setting: one robot at the centre circle with active gaze.
extends: match.yaml
