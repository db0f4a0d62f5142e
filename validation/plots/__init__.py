"""The report of a `sinterbed run` output folder and its figures (`python3 -m validation.plots.run_report`)."""
