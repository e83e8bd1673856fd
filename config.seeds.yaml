# The seed-robustness overlay: config.yaml with a second seed set (every scene's
# disturbance seed + 100, the stress-free study's networks 7-12 instead of 1-6), the same
# networks and everything else. Run once (`snakemake --cores 2 --configfile
# config.seeds.yaml --directory <elsewhere>`), then `python -m springflow.seedcheck
# <default run> <seeds run> --out docs/seed-robustness.json` records which verdicts flip
# (seed-sensitive); the results page marks them.
scenes:
  energy_ratio: {seed: 101}
  energy_ratio_nomom: {seed: 101}
  energy_ratio_long: {seed: 101}
  strain_law: {seed: 102}
  spectra: {seed: 103}
  spectra_table: {seed: 104}
  energy_paper_dt: {seed: 108}
  breathing: {seed: 109}
  crumpling: {seed: 105}
  crumpling_dt: {seed: 105}
  crumpling_amorphous: {seed: 105}
  crumpling_family: {seed: 105}
  speeds: {seed: 106}
  speeds_gaussian: {seed: 107}
stress_free_study:
  seeds: [7, 8, 9, 10, 11, 12]
