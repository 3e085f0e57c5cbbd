"""Compiled hot loops: pure numbers in, pure numbers out (no config objects, no I/O)."""
