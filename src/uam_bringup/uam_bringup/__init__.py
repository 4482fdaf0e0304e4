"""Starting and judging whole runs: scenarios, the in-process runner, the graph launcher,
scoring, the paper reproduction and the `uam` command."""
