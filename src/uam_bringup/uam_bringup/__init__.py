"""Starting and judging whole runs: scenarios, the in-process runner, the graph launcher,
scoring, the paper reproduction and the `uam` command. The Python API (`run`, `Result`:
uam_bringup/api.py, docs/python_api.md) is re-exported here; its imports wait for the call, so
importing the package stays cheap."""

from uam_bringup.api import Result, RunFailed, run

__all__ = ['Result', 'RunFailed', 'run']
