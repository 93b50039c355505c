# Distributed runs (label mpi): each case serially and under mpirun -np 1, 2, 3, 4
# (oversubscribed, one thread a rank), compared field by field with the serial run's final
# checkpoint, bit for bit; particles must cross subdomains and the domain must re-balance.
# The mercury cylinder is shortened to 4 cm at dx = 2 mm (1,570 particles) and heated along
# a line across it (heat_axis x), so that the expansion carries particles across the cuts,
# which run across the cylinder's axis.
# A checkpoint written on 3 ranks restarts on 2 and on 1 and ends as the uninterrupted run.
# A build without MPI instead checks that it refuses mpirun's ranks.
set(_mpi_dir "${CMAKE_CURRENT_LIST_DIR}")
if(ARMANDO_MPI)
  set(_cmp /usr/bin/python3 "${_mpi_dir}/compare_ranks.py" --app "$<TARGET_FILE:armando>"
           --mpirun "${MPIEXEC_EXECUTABLE}")
  set(_balance --set parallel.rebalance_every=5 --set parallel.rebalance_threshold=0.005
               --set output.checkpoint=true)
  add_test(NAME mpi_sod_ranks COMMAND ${_cmp} --case "${CMAKE_SOURCE_DIR}/configs/sod.yaml"
           --steps 60 --out "${CMAKE_BINARY_DIR}/mpi_tests/sod" ${_balance}
           --restart-from 3 --restart-with 2 1 --restart-step 30)
  # Terms with a prepass (their results exchanged into the halo): physical viscosity in the
  # dam break and the mercury, artificial heat in the mercury, and the stress of a solid
  # with both Bonet-Lok corrections in the copper plate impact (1D; plates 4 mm each, 800
  # particles, so the impact face is a cut at np 2 and 4 and its stresses reach across; the
  # target comes at -300 m/s so that particles cross the other cuts within 100 steps; the
  # threshold is below one particle's share of a rank, 1/400). Without the exchange of the
  # correction each of these runs differs from the serial one.
  add_test(NAME mpi_dam_break_slice_ranks COMMAND ${_cmp}
           --case "${_mpi_dir}/dam_break_slice.yaml" --steps 100
           --out "${CMAKE_BINARY_DIR}/mpi_tests/dam_break_slice" ${_balance}
           --set terms.3.type=viscosity --set materials.water.viscosity=1.0e-3)
  add_test(NAME mpi_mercury_cylinder_ranks COMMAND ${_cmp}
           --case "${CMAKE_SOURCE_DIR}/configs/mercury_cylinder_3d.yaml" --steps 60
           --out "${CMAKE_BINARY_DIR}/mpi_tests/mercury_cylinder" ${_balance}
           --set particles.0.dx=2.0e-3 --set particles.0.length=0.04
           "--set=particles.0.heat_centre=[0.0, 0.0, 0.015]"
           "--set=particles.0.heat_axis=[1.0, 0.0, 0.0]" --set output.writers=[]
           --set terms.2.type=viscosity --set terms.3.type=artificial_heat
           --set materials.mercury.viscosity=1.5e-3)
  add_test(NAME mpi_copper_impact_ranks COMMAND ${_cmp}
           --case "${CMAKE_SOURCE_DIR}/configs/copper_plate_impact_1d.yaml" --steps 100
           --out "${CMAKE_BINARY_DIR}/mpi_tests/copper_impact" ${_balance}
           --set terms.0.velocity_gradient=bonet_lok --set terms.0.correction=bonet_lok
           --set output.writers=[] "--set=particles.1.v=[-300.0]"
           --set parallel.rebalance_threshold=0.002 "--set=particles.0.min=[-0.004]"
           "--set=particles.1.max=[0.004]")
  # A fresh setup builds on each rank only its part of every region (every test above checks
  # each rank's setup_built against N / np + one a region); the setup paths those cases do
  # not take, a few steps each against the serial run: FLUKA heating sampled on each rank's
  # particles (the fluka spot at dx = 2 mm, 1,570 particles), a velocity profile with
  # clamped wall rows (the oscillating plate, 1,650 particles) and a particle file (the
  # rotating disc).
  set(_setup_sets --steps 10 --setup-only --ranks 2 3 --set output.checkpoint=true
                  --set output.writers=[])
  add_test(NAME mpi_setup_fluka_ranks COMMAND ${_cmp}
           --case "${CMAKE_SOURCE_DIR}/configs/fluka_spot_3d.yaml" ${_setup_sets}
           --out "${CMAKE_BINARY_DIR}/mpi_tests/setup_fluka" --set particles.0.dx=2.0e-3)
  add_test(NAME mpi_setup_velocity_profile_ranks COMMAND ${_cmp}
           --case "${CMAKE_SOURCE_DIR}/configs/oscillating_plate_2d.yaml" ${_setup_sets}
           --out "${CMAKE_BINARY_DIR}/mpi_tests/setup_velocity_profile")
  add_test(NAME mpi_setup_particle_file_ranks COMMAND ${_cmp}
           --case "${CMAKE_SOURCE_DIR}/configs/rigid_rotation_2d.yaml" ${_setup_sets}
           --out "${CMAKE_BINARY_DIR}/mpi_tests/setup_particle_file")
  # A mesh region: each rank counts the lattice points of its own chunks of planes and
  # locates those of its rows' planes only (no rank lists the whole mesh's points); and a
  # mesh with a setup that needs every particle (a ghost tank regularised by mass), where
  # every rank sprays the whole mesh, then keeps its share.
  if(ARMANDO_GMSH)
    add_test(NAME mpi_setup_mesh_ranks COMMAND ${_cmp}
             --case "${_mpi_dir}/mesh_cylinder_3d.yaml" ${_setup_sets}
             --out "${CMAKE_BINARY_DIR}/mpi_tests/setup_mesh"
             "--set=particles.0.path=${ARMANDO_TEST_MESHES}/cylinder_d2_l8_free.bdf")
    add_test(NAME mpi_setup_mesh_ghost_ranks COMMAND ${_cmp}
             --case "${_mpi_dir}/mesh_disc_ghost_2d.yaml" ${_setup_sets} --whole-setup
             --out "${CMAKE_BINARY_DIR}/mpi_tests/setup_mesh_ghost"
             "--set=particles.0.path=${ARMANDO_TEST_MESHES}/disc_r1_free.bdf")
    set_tests_properties(mpi_setup_mesh_ranks mpi_setup_mesh_ghost_ranks PROPERTIES
                         LABELS mpi TIMEOUT 600 PROCESSORS 2)
  endif()
  # Halo exchanges and migrations go point to point to the ranks within reach (the default,
  # above); the first version's all-to-all over all ranks gives the same run.
  add_test(NAME mpi_halo_all_to_all_ranks COMMAND ${_cmp}
           --case "${CMAKE_SOURCE_DIR}/configs/mercury_cylinder_3d.yaml" --steps 60 --ranks 3
           --out "${CMAKE_BINARY_DIR}/mpi_tests/halo_all_to_all" ${_balance}
           --set particles.0.dx=2.0e-3 --set particles.0.length=0.04
           "--set=particles.0.heat_centre=[0.0, 0.0, 0.015]"
           "--set=particles.0.heat_axis=[1.0, 0.0, 0.0]" --set output.writers=[]
           --set terms.2.type=viscosity --set terms.3.type=artificial_heat
           --set materials.mercury.viscosity=1.5e-3 --set parallel.halo_exchange=all_to_all)
  # Cost-weighted cuts (parallel.balance: cost): on the Sod tube (a dense and a sparse half,
  # one h: four times the neighbours on the dense side) the cut moves toward the dense side,
  # and the runs stay the serial one bit for bit; so does the 3D dam-break slice.
  add_test(NAME mpi_cost_balance_cuts_toward_cost
           COMMAND /usr/bin/python3 "${_mpi_dir}/cost_balance.py" --app "$<TARGET_FILE:armando>"
                   --mpirun "${MPIEXEC_EXECUTABLE}" --case "${CMAKE_SOURCE_DIR}/configs/sod.yaml"
                   --out "${CMAKE_BINARY_DIR}/mpi_tests/cost_balance")
  add_test(NAME mpi_sod_cost_balance_ranks COMMAND ${_cmp}
           --case "${CMAKE_SOURCE_DIR}/configs/sod.yaml" --steps 60 --ranks 2 3 4
           --out "${CMAKE_BINARY_DIR}/mpi_tests/sod_cost" ${_balance}
           --set parallel.balance=cost)
  add_test(NAME mpi_dam_break_slice_cost_balance_ranks COMMAND ${_cmp}
           --case "${_mpi_dir}/dam_break_slice.yaml" --steps 100 --ranks 2 4
           --out "${CMAKE_BINARY_DIR}/mpi_tests/dam_break_slice_cost" ${_balance}
           --set parallel.balance=cost)
  # Each rank of a restart reads only its rows of the checkpoint: a NaN in the last rank's
  # rows stops every rank alike (exit 2, one message naming the row), no hang.
  add_test(NAME mpi_bad_checkpoint_share_stops_all
           COMMAND /usr/bin/python3 "${_mpi_dir}/bad_share.py" --app "$<TARGET_FILE:armando>"
                   --mpirun "${MPIEXEC_EXECUTABLE}" --case "${CMAKE_SOURCE_DIR}/configs/sod.yaml"
                   --out "${CMAKE_BINARY_DIR}/mpi_tests/bad_share")
  # HDF5 snapshots and checkpoints written by every rank into one file (parallel HDF5) are the
  # serial run's files, dataset by dataset, and the gathered ones row for row; a checkpoint
  # written so by 3 ranks restarts on 2 and 1 to the serial end. A build whose HDF5 is serial
  # expects the gathered fallback, said in the run log.
  if(ARMANDO_HDF5_PARALLEL)
    set(_h5_expect collective)
  else()
    set(_h5_expect gathered)
  endif()
  add_test(NAME mpi_collective_hdf5_files
           COMMAND /usr/bin/python3 "${_mpi_dir}/collective_h5.py" --app "$<TARGET_FILE:armando>"
                   --mpirun "${MPIEXEC_EXECUTABLE}" --case "${CMAKE_SOURCE_DIR}/configs/sod.yaml"
                   --out "${CMAKE_BINARY_DIR}/mpi_tests/collective_h5" --expect ${_h5_expect})
  # A rank that fails alone (a test term throws on rank 1 from step 6) ends the job with its
  # message and no hang, while a collective HDF5 run file is open (per_snapshot: false): the
  # failing rank leaves the file to MPI_Abort instead of closing it on its own.
  add_library(failing_rank_plugin MODULE "${_mpi_dir}/failing_rank_plugin.cpp")
  target_link_libraries(failing_rank_plugin PRIVATE armando_framework)
  set_target_properties(failing_rank_plugin PROPERTIES PREFIX "lib"
                        LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/tests/mpi_plugins")
  add_test(NAME mpi_rank_failing_alone_ends_job
           COMMAND bash -c "out=$(timeout 120 \"$@\" 2>&1); rc=$?; printf '%s\\n' \"$out\"; test $rc -ne 0 && test $rc -ne 124 && grep -q 'error on rank 1 of 3: step 7 (t = [^)]*): fail_on_rank: rank 1 fails at step 6' <<< \"$out\"" _
                   "${MPIEXEC_EXECUTABLE}" --allow-run-as-root --oversubscribe -np 3
                   $<TARGET_FILE:armando> run "${CMAKE_SOURCE_DIR}/configs/sod.yaml" --steps 20
                   --output "${CMAKE_BINARY_DIR}/mpi_tests/failing_alone" --overwrite --quiet
                   "--set=plugins=[$<TARGET_FILE:failing_rank_plugin>]"
                   --set terms.2.type=fail_on_rank --set terms.2.at_step=6
                   "--set=output.writers=[{type: hdf5, every: 2, per_snapshot: false}]")
  # A rank killed mid-run (SIGKILL) ends the job, and the newest checkpoint is whole.
  add_test(NAME mpi_killed_rank_ends_job COMMAND /usr/bin/python3 "${_mpi_dir}/kill_rank.py"
           --app "$<TARGET_FILE:armando>" --mpirun "${MPIEXEC_EXECUTABLE}"
           --case "${_mpi_dir}/dam_break_slice.yaml" --out "${CMAKE_BINARY_DIR}/mpi_tests/killed")
  # Ghost walls across subdomain borders: the 2D dam break in a tank of ghost walls (corner
  # images), coarsened to dx = 1 cm (800 particles), no-slip with physical viscosity (the
  # ghosts' own prepass is read by real particles on other ranks); and with summation
  # density (the ghosts' refreshed density) on 3 and 4 ranks.
  set(_ghost_case "${CMAKE_SOURCE_DIR}/configs/dam_break_2d_ghost.yaml")
  set(_ghost_sets --set particles.0.dx=0.01 --set boundaries.0.slip=no
                  --set terms.3.type=viscosity --set materials.water.viscosity=1.0e-3
                  --set output.writers=[])
  add_test(NAME mpi_ghost_walls_ranks COMMAND ${_cmp} --case "${_ghost_case}" --steps 100
           --out "${CMAKE_BINARY_DIR}/mpi_tests/ghost_walls" ${_balance} ${_ghost_sets})
  add_test(NAME mpi_ghost_walls_summation_ranks COMMAND ${_cmp} --case "${_ghost_case}"
           --steps 100 --ranks 3 4 --out "${CMAKE_BINARY_DIR}/mpi_tests/ghost_walls_summation"
           ${_balance} ${_ghost_sets} --set density=summation)
  # A plugin term with a prepass that does not declare its results is refused on ranks
  # (exit 2, naming the term and its case line).
  add_library(undeclared_prepass_plugin MODULE "${_mpi_dir}/undeclared_prepass_plugin.cpp")
  target_link_libraries(undeclared_prepass_plugin PRIVATE armando_framework)
  set_target_properties(undeclared_prepass_plugin PROPERTIES PREFIX "lib"
                        LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/tests/mpi_plugins")
  add_test(NAME mpi_undeclared_prepass_refused
           COMMAND bash -c "out=$(\"$@\" 2>&1); rc=$?; printf '%s\\n' \"$out\"; test $rc -eq 2 && grep -q \"sod.yaml:[0-9]*:[0-9]*: term 'undeclared_prepass' (terms\\[2\\]) has a prepass whose results it does not declare\" <<< \"$out\"" _
                   "${MPIEXEC_EXECUTABLE}" --allow-run-as-root --oversubscribe -np 2
                   $<TARGET_FILE:armando> run "${CMAKE_SOURCE_DIR}/configs/sod.yaml" --steps 1
                   --output "${CMAKE_BINARY_DIR}/mpi_tests/undeclared_prepass" --overwrite
                   "--set=plugins=[$<TARGET_FILE:undeclared_prepass_plugin>]"
                   --set terms.2.type=undeclared_prepass)
  # A term that cannot run on ranks (the total-Lagrangian solid's bonds) is refused the same
  # way, before any particle is made.
  add_test(NAME mpi_total_lagrangian_refused
           COMMAND bash -c "out=$(\"$@\" 2>&1); rc=$?; printf '%s\\n' \"$out\"; test $rc -eq 2 && grep -q \"oscillating_plate_tlsph_2d.yaml:[0-9]*:[0-9]*: term 'total_lagrangian' (terms\\[[0-9]\\]) does not run on several ranks\" <<< \"$out\"" _
                   "${MPIEXEC_EXECUTABLE}" --allow-run-as-root --oversubscribe -np 2
                   $<TARGET_FILE:armando> run "${CMAKE_SOURCE_DIR}/configs/oscillating_plate_tlsph_2d.yaml"
                   --steps 1 --output "${CMAKE_BINARY_DIR}/mpi_tests/total_lagrangian" --overwrite)
  # Each pair once (nnps pairs: once, the default where every term has a pair form) under
  # mpirun: a rank takes every pair with one of its particles, a pair across a cut on both
  # ranks, and keeps only its own particles' shares (no reverse halo); the pairs of each
  # particle add in the serial run's order (the schedule's slabs and colours cut from the
  # whole run's grid), so the runs equal the serial once run bit for bit (and differ from
  # the gather pass, checked). The mercury cylinder (artificial viscosity), the 3D dam-break
  # slice (fixed walls), the Sod tube (summation density in pairs, signal viscosity with its
  # heat part) with a restart of a 3-rank checkpoint on 2 and 1, and the 2D ghost-walled dam
  # break (the default choice, continuity and summation). The default `pairs` of the other
  # tests is gather (compare_ranks.py), so both passes are tested across ranks.
  add_test(NAME mpi_pairs_once_mercury_ranks COMMAND ${_cmp} --pairs once
           --case "${CMAKE_SOURCE_DIR}/configs/mercury_cylinder_3d.yaml" --steps 60
           --out "${CMAKE_BINARY_DIR}/mpi_tests/pairs_once_mercury" ${_balance}
           --set particles.0.dx=2.0e-3 --set particles.0.length=0.04
           "--set=particles.0.heat_centre=[0.0, 0.0, 0.015]"
           "--set=particles.0.heat_axis=[1.0, 0.0, 0.0]" --set output.writers=[])
  add_test(NAME mpi_pairs_once_dam_break_slice_ranks COMMAND ${_cmp} --pairs once
           --case "${_mpi_dir}/dam_break_slice.yaml" --steps 100 --ranks 2 4
           --out "${CMAKE_BINARY_DIR}/mpi_tests/pairs_once_dam_break_slice" ${_balance})
  add_test(NAME mpi_pairs_once_sod_ranks COMMAND ${_cmp} --pairs once
           --case "${CMAKE_SOURCE_DIR}/configs/sod.yaml" --steps 60 --ranks 2 3 4
           --out "${CMAKE_BINARY_DIR}/mpi_tests/pairs_once_sod" ${_balance}
           --restart-from 3 --restart-with 2 1 --restart-step 30)
  add_test(NAME mpi_pairs_once_ghost_walls_ranks COMMAND ${_cmp} --pairs default
           --case "${_ghost_case}" --steps 100 --ranks 2 3 4
           --out "${CMAKE_BINARY_DIR}/mpi_tests/pairs_once_ghost_walls" ${_balance}
           --set particles.0.dx=0.01 --set boundaries.0.slip=no --set output.writers=[])
  add_test(NAME mpi_pairs_once_ghost_walls_summation_ranks COMMAND ${_cmp} --pairs default
           --case "${_ghost_case}" --steps 100 --ranks 3 4
           --out "${CMAKE_BINARY_DIR}/mpi_tests/pairs_once_ghost_walls_summation" ${_balance}
           --set particles.0.dx=0.01 --set boundaries.0.slip=no --set output.writers=[]
           --set density=summation)
  # Variable h (Sedov 2D, smoothing from the density, coarsened to dx = 4 cm: 489
  # particles): blocks of unequal h, whose pair values must not depend on the other h a
  # (half) block holds.
  add_test(NAME mpi_pairs_once_sedov_ranks COMMAND ${_cmp} --pairs once
           --case "${CMAKE_SOURCE_DIR}/configs/sedov_2d.yaml" --steps 200 --ranks 2 3 4
           --out "${CMAKE_BINARY_DIR}/mpi_tests/pairs_once_sedov" ${_balance}
           --set particles.0.dx=0.04 --set particles.0.heat_sigma=0.06 --set output.writers=[])
  # Where bit for bit is not reached (docs/mpi.md, "Same answer"): h from the density and
  # the grid rebuilt only every 5 steps (nnps.refresh: 5), so that a rank rebuilds at other
  # steps than the serial run, on the cells of another largest h: round-off, bounded here
  # by 1e-13 of each field's largest value over 100 steps (measured 2.9e-15).
  add_test(NAME mpi_variable_h_refresh_within_bound COMMAND ${_cmp} --pairs once
           --case "${CMAKE_SOURCE_DIR}/configs/sedov_2d.yaml" --steps 100 --ranks 2 3
           --tolerance 1e-13 --out "${CMAKE_BINARY_DIR}/mpi_tests/variable_h_refresh"
           ${_balance} --set particles.0.dx=0.04 --set particles.0.heat_sigma=0.06
           --set output.writers=[] --set nnps.refresh=5)
  set_tests_properties(mpi_pairs_once_mercury_ranks mpi_pairs_once_dam_break_slice_ranks
                       mpi_pairs_once_sedov_ranks mpi_variable_h_refresh_within_bound
                       mpi_pairs_once_sod_ranks mpi_pairs_once_ghost_walls_ranks
                       mpi_pairs_once_ghost_walls_summation_ranks
                       PROPERTIES LABELS mpi TIMEOUT 600 PROCESSORS 2)
  # The setup's memory check adds the shares of a node's ranks (MPI_COMM_TYPE_SHARED) and
  # compares the sum with the node's memory, declared by ARMANDO_NODE_MEMORY here: refused
  # (exit 2, naming the node and the figures) or run, on either side of the figures; with
  # ARMANDO_RANKS_PER_NODE=2 a case larger than the node runs on 4 ranks, two a node.
  add_test(NAME mpi_node_memory_check
           COMMAND /usr/bin/python3 "${_mpi_dir}/node_memory.py" --app "$<TARGET_FILE:armando>"
                   --mpirun "${MPIEXEC_EXECUTABLE}" --case "${CMAKE_SOURCE_DIR}/configs/sod.yaml"
                   --out "${CMAKE_BINARY_DIR}/mpi_tests/node_memory")
  # Only `run` runs on several ranks; a bad case is reported once, exit 2.
  add_test(NAME mpi_other_commands_refuse_ranks
           COMMAND "${MPIEXEC_EXECUTABLE}" --allow-run-as-root --oversubscribe -np 2
                   $<TARGET_FILE:armando> check "${CMAKE_SOURCE_DIR}/configs/sod.yaml")
  set_tests_properties(mpi_other_commands_refuse_ranks PROPERTIES WILL_FAIL TRUE)
  set_tests_properties(mpi_sod_ranks mpi_sod_cost_balance_ranks mpi_cost_balance_cuts_toward_cost
                       mpi_dam_break_slice_cost_balance_ranks
                       mpi_dam_break_slice_ranks mpi_mercury_cylinder_ranks
                       mpi_copper_impact_ranks mpi_ghost_walls_ranks
                       mpi_ghost_walls_summation_ranks mpi_undeclared_prepass_refused
                       mpi_total_lagrangian_refused
                       mpi_killed_rank_ends_job mpi_other_commands_refuse_ranks
                       mpi_bad_checkpoint_share_stops_all mpi_collective_hdf5_files
                       mpi_rank_failing_alone_ends_job mpi_setup_fluka_ranks
                       mpi_setup_velocity_profile_ranks mpi_setup_particle_file_ranks
                       mpi_halo_all_to_all_ranks mpi_node_memory_check
                       PROPERTIES LABELS mpi TIMEOUT 600 PROCESSORS 2)
else()
  # The real binary of a build without MPI (ARMANDO_MPI=OFF; CI builds with MPI, so this runs
  # only in a serial build: cmake -DARMANDO_MPI=OFF, then ctest -L mpi). The check itself is
  # unit-tested in either build (tests/unit/launch_refusal_test.cpp). As the launcher's rank 0
  # it says why, exit 2; as another rank it exits 2 silently (the message comes once a job).
  set(_refusal "built without MPI (cmake -DARMANDO_MPI=ON")
  add_test(NAME mpi_serial_build_refuses_ranks
           COMMAND bash -c "out=$(env OMPI_COMM_WORLD_SIZE=3 OMPI_COMM_WORLD_RANK=0 \"$@\" 2>&1); rc=$?; printf '%s\\n' \"$out\"; test $rc -eq 2 && grep -qF 'started as one of 3 ranks (mpirun -np 3), but this armando was ${_refusal}' <<< \"$out\" && other=$(env OMPI_COMM_WORLD_SIZE=3 OMPI_COMM_WORLD_RANK=1 \"$@\" 2>&1); test $? -eq 2 && test -z \"$other\"" _
                   $<TARGET_FILE:armando> run "${CMAKE_SOURCE_DIR}/configs/sod.yaml" --steps 1
                   --output "${CMAKE_BINARY_DIR}/mpi_tests/serial_refusal")
  set(_serial_tests mpi_serial_build_refuses_ranks)
  # Under a real mpirun (when one is installed) every rank exits 2 and the message comes once.
  find_program(_mpirun NAMES mpirun mpiexec)
  if(_mpirun)
    add_test(NAME mpi_serial_build_refuses_mpirun
             COMMAND bash -c "out=$(\"$@\" 2>&1); rc=$?; printf '%s\\n' \"$out\"; test $rc -ne 0 && test $(grep -cF '${_refusal}' <<< \"$out\") -eq 1" _
                     "${_mpirun}" --allow-run-as-root --oversubscribe -np 2 $<TARGET_FILE:armando>
                     run "${CMAKE_SOURCE_DIR}/configs/sod.yaml" --steps 1
                     --output "${CMAKE_BINARY_DIR}/mpi_tests/serial_refusal_mpirun")
    list(APPEND _serial_tests mpi_serial_build_refuses_mpirun)
  endif()
  set_tests_properties(${_serial_tests} PROPERTIES LABELS mpi TIMEOUT 120)
endif()
