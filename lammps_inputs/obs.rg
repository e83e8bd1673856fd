# Per-replica radius of gyration (from particle positions) every ${rg_every} steps,
# and optionally a halt once every replica has collapsed below ${halt_rg}.
compute         rg_replica all gyration/chunk replica
if "${rg_every} > 0" then &
  "fix rg all ave/time ${rg_every} 1 ${rg_every} c_rg_replica mode vector file ${prefix}rg.txt format ' %.16e'"
if "${halt_rg} > 0" then &
  "variable rg_largest equal max(c_rg_replica)" &
  "fix collapsed all halt ${rg_every} v_rg_largest < ${halt_rg} error continue message yes"
