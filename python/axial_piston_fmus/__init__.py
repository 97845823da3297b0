"""Axial piston machine FMUs: the Python side.

Co-simulation master (``cosim``), system studies through SSP (``run_ssp``,
``study_errors``, ``regeneration``), controller characteristics
(``mmc_characteristics``, ``d1fb_characteristics``, ``hp_characteristics``,
``c24_over_centre``), the thesis appendix-A sweeps, validation and tuning
against measured data (``validate``, ``tune``, ``bench_ga``, package
``validation``), parameter-library tools (``build_library``,
``scale_machine``, ``make_generic``) and the ``demo``. Each is a console
command of the same name (``<command> --help``) and a module with a
``main(argv)``; ``paths`` and ``units`` are shared by all.
"""
