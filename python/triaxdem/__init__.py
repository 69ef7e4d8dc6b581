"""Post-processing for triax-dem result files.

``triaxdem.results`` reads and checks the HDF5 files the solver writes;
``triaxdem.analysis`` turns the arrays into the quantities the study reports
(friction, dilatancy and contractancy angles, moduli, void-ratio maps, ...).
The package deliberately imports nothing at top level so that
``python -m triaxdem.results`` runs cleanly.
"""

__all__ = ["analysis", "results"]
