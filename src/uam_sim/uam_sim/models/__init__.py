"""Plant models behind one interface (base.py), by name (registry.py): the planar model of the
paper, and the joint servo they share."""
