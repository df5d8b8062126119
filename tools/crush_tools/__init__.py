"""crush's Python tools: the commands `crush sweep`, `crush calibrate` and `crush extract` run
(sweep, calibrate, extract), the pictures of a run (plot_run, plot_meso, plot_packing, plot_noh,
plot_relaxation, plot_rz_cell, plot_calibration), and revolve (an rz snapshot turned into a 3D
mesh for ParaView). Run one as `python3 -m crush_tools.NAME ...` with this folder's parent on
PYTHONPATH, through `tools/crush-tool NAME ...`, or as a file (`tools/crush_tools/NAME.py ...`).
Debian's python3-numpy, -scipy, -matplotlib, -h5py and -yaml are all they need."""
