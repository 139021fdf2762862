"""jattn: learning joint attention by pointing, after Doniec, Sun & Scassellati (2006)."""

__version__ = "0.1.0"
