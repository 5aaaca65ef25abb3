# sources of src/phases (paths relative to src/); append your own lines only
list(APPEND DT3_SOURCES phases/setup.cpp phases/insert.cpp phases/insert_hull.cpp phases/flip.cpp phases/flip_kernels.cpp
     phases/flip_local.cpp phases/cavity.cpp phases/batches.cpp phases/pipeline.cpp phases/stats.cpp)
list(APPEND DT3_SOURCES phases/repair.cpp phases/repair_star.cpp phases/repair_splay.cpp
     phases/repair_patch.cpp)
list(APPEND DT3_SOURCES phases/memory_budget.cpp phases/output.cpp)
list(APPEND DT3_SOURCES phases/cavity_parallel.cpp)
list(APPEND DT3_SOURCES phases/cavity_inserter.cpp)
list(APPEND DT3_SOURCES phases/cavity_pace.cpp)
