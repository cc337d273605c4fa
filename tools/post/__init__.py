"""Post-processing of a run directory (tools/run_post.py): plots and the joined ParaView index."""
