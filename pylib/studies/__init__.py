"""What combines many runs: the tube's angle-vs-Ca table and fits (:mod:`.tube_table`), the
bridge's rupture-mode and transfer-ratio table (:mod:`.bridge_table`), and the calibration
of the model's constants (:mod:`.calibrate`)."""
