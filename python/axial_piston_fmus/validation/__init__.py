"""Validation and auto-tuning pipeline for the machine FMUs (driven by fmpy).

Modules:
  units        unit tables and conversion to SI per quantity
  presets      the two validation setups (PVplus with measured setting-chamber
               pressure; C24 with the D1FB valve) and their channels
  data         the measured-data CSV format: parser with precise errors
  sensors      LVDT / angle sensor models (gain, offset, delay, lag), delay alignment
  preprocess   zero-phase low-pass, resampling, smoothing, with a change report
  simulate     simulation of a machine FMU against a measured test
  metrics      RMS/max/steady-state error, rise and settling time per step
  report       PNG figures and a self-contained HTML page
  tuning       objective, GA (pymoo), gradient methods (scipy), dask evaluation
  sensitivity  finite-difference Jacobian, Fisher information, identifiability
  paramfile    tuned parameters as a description file the packer accepts
"""
