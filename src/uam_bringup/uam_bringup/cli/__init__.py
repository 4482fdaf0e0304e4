"""`uam`: the project's command line (main.py builds it), one module per subcommand."""
