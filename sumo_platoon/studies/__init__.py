"""Studies: sweeps over scenario keys, multi-platoon corridors, the paper's reproduction.

- ``sweep``: sweep files (base scenario, ``[grid]``, ``[[case]]``, ``platoons``) and points
- ``runner``: one process per point, resumable point folders, results.csv, Dask
- ``worker``: the process that runs one point
- ``backends``: a point as a SUMO run or a reference-integrator run, then the measures
- ``tables``, ``ranking``: the paper's Tables 2-7 and rankings beside ours
- ``reproduce``: ``sumo-platoon reproduce``; ``conventions``: open conventions tested

No module here imports libsumo; the SUMO backend reaches it through
``sumo_platoon.sumo.run_entry.run`` (the entry ``api.run`` and the CLI use) inside a worker
process. See docs/studies.md.
"""
