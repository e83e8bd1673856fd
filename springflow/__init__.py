"""springflow: geometry and dynamics of spring networks of spherical topology.

Rooms of the library
--------------------
- :mod:`springflow.mesh`      -- network builders (Caspar--Klug, amorphous) and topology;
- :mod:`springflow.lammps`    -- LAMMPS data files, input rendering, running, log parsing;
- :mod:`springflow.relax`     -- relaxation to the lowest-energy shape with LAMMPS minimizers;
- :mod:`springflow.analysis`  -- observables (one module per observable);
- :mod:`springflow.plotting`  -- figures.

Units throughout: length l0 (spring rest length), mass m, time tau0 = sqrt(m/k0).
"""

__version__ = "0.1.0"
