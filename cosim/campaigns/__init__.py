"""Robustness campaigns on Dask: campaign files (spec), one run as a task (tasks), the runner, the table and its pictures."""
