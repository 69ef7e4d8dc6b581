title: Unload-reload cycle in the elastic range (E on loading and on reloading)
base: C6
varies: loading.unload_at_strain
figures: [fig03]
cases:
  cycle: {loading: {target_strain: 0.007, unload_at_strain: 0.004, unload_by_strain: 0.002},
          output: {interval_strain: 0.00005, snapshot_strains: [0]}}
smoke: [cycle]
