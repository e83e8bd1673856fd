"""springflow from Python: build the (7,0) icosadeltahedron, relax it with LAMMPS, disturb
it, integrate a small ensemble and plot E_K(t). A few seconds on one core.

    python examples/tutorial.py [output_dir]
"""

import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import springflow as sf  # noqa: E402

out = Path(sys.argv[1] if len(sys.argv) > 1 else "tutorial_output")
out.mkdir(parents=True, exist_ok=True)

# 1. the network: Caspar-Klug (7,0), V = 10 T + 2 = 492 particles, springs of length l0
mesh = sf.regular(7, 0)
print(f"(7,0): V = {mesh.V}, E = {mesh.E}, F = {mesh.F}")

# 2. its lowest-energy shape (LAMMPS minimization to max|l - l0| < 1e-10 l0)
relaxed = sf.relax(mesh, sf.RelaxStrategy(dl_c=1e-10), workdir=out / "relax")
print(f"relaxed: max|l - l0| = {relaxed.max_dl:.1e} l0 after {relaxed.iterations} iterations")

# 3. four replicas disturbed by random velocities of magnitude Gamma = 0.1 v0; a timestep
#    well inside the velocity-Verlet limit 2/omega_max, from an energy budget of 1e-4
omega = sf.largest_frequency(relaxed.positions, mesh.bonds)
dt = float(f"{sf.dt_for_budget(1e-4, omega):.3g}")
ens = sf.build_ensemble(relaxed.positions, mesh.bonds, {"kind": "uniform", "gamma": 0.1},
                        replicas=4, seed=1)
print(f"omega_max = {omega:.3f} / tau0: dt = {dt} tau0 (limit {sf.dt_limit(omega):.3f})")

# 4. NVE velocity-Verlet in LAMMPS for 50 tau0, per-replica energies every 0.1 tau0
steps = int(round(50.0 / dt))
run = sf.run_nve(ens, dt=dt, steps=steps, workdir=out / "nve",
                 observables={"energies": max(1, int(round(0.1 / dt)))})
print(f"{run.steps} steps, max relative energy error {run.max_rel_energy_error:.1e}")

# 5. E_K(t) of each replica (columns: E_K, E_P per replica)
step, values = sf.read_ave_time_vector(run.files["energies"])
t = step * dt
fig, ax = plt.subplots(figsize=(5, 3.2), constrained_layout=True)
for r in range(ens.replicas):
    ax.plot(t, values[:, r, 0], lw=0.7, label=f"replica {r}")
ax.set(xlabel=r"time $t$ ($\tau_0$)", ylabel=r"kinetic energy $E_K$ ($k_0 \ell_0^2$)",
       title=r"(7,0), $\Gamma$ = 0.1")
ax.legend(fontsize=7)
fig.savefig(out / "kinetic_energy.png", dpi=150)
print(f"wrote {out / 'kinetic_energy.png'}")
