"""sinterbed's validation suite and the studies behind `sinterbed validate`, `calibrate`, `predict`
and `report`, run as modules of this package (`python3 -m validation.validate ...`, with the folder
above this one on PYTHONPATH; the sinterbed front end starts them so)."""
