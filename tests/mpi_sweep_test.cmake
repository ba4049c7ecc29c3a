# The distributed sweep against a single process (docs/distributed-sweeps.md),
# run by ctest when MPI was found: `mpirun -np 2 vppsim sweep` must write the
# same sweep.csv bytes as a plain `vppsim sweep`, and must resume under MPI
# too (rank 0 reads the journal): the MPI journal is cut back to five records
# and half a line, and the rerun must end with the same bytes and every grid
# index exactly once in the journal.
#
#   cmake -DVPPSIM=... -DMPIEXEC=... -DSCENARIO=... -DSET=... -DPOINTS=... -DOUT=... -P mpi_sweep_test.cmake

function(run_checked)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "exit status ${status}: ${ARGN}\n${out}\n${err}")
  endif()
endfunction()

function(expect_same_file a b)
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${a} ${b} RESULT_VARIABLE differ)
  if(differ)
    file(READ ${a} text_a)
    file(READ ${b} text_b)
    message(FATAL_ERROR "${a} and ${b} differ:\n${text_a}\n---\n${text_b}")
  endif()
endfunction()

file(REMOVE_RECURSE ${OUT})
set(sweep sweep ${SCENARIO} --set ${SET} --no-plots --quiet)
set(mpi ${MPIEXEC} --oversubscribe -np 2 ${VPPSIM} ${sweep})

run_checked(${VPPSIM} ${sweep} --threads 1 --out ${OUT}/single)
run_checked(${mpi} --out ${OUT}/mpi)
expect_same_file(${OUT}/single/sweep.csv ${OUT}/mpi/sweep.csv)

# Resume under MPI from a torn journal: the header, five records and half
# of the sixth line.
file(STRINGS ${OUT}/mpi/sweep.journal lines)
list(SUBLIST lines 0 6 kept)
list(GET lines 6 torn)
string(LENGTH "${torn}" length)
math(EXPR half "${length} / 2")
string(SUBSTRING "${torn}" 0 ${half} torn)
list(JOIN kept "\n" text)
file(WRITE ${OUT}/mpi/sweep.journal "${text}\n${torn}")
file(REMOVE ${OUT}/mpi/sweep.csv)
run_checked(${mpi} --out ${OUT}/mpi)
expect_same_file(${OUT}/single/sweep.csv ${OUT}/mpi/sweep.csv)

file(STRINGS ${OUT}/mpi/sweep.journal lines)
list(REMOVE_AT lines 0)
set(indices)
foreach(line IN LISTS lines)
  string(REGEX MATCH "^[0-9]+\t" index "${line}")
  list(APPEND indices "${index}")
endforeach()
list(LENGTH indices records)
list(REMOVE_DUPLICATES indices)
list(LENGTH indices distinct)
if(NOT records EQUAL POINTS OR NOT distinct EQUAL POINTS)
  message(FATAL_ERROR "the journal has ${records} records of ${distinct} grid indices, the map ${POINTS} points")
endif()
