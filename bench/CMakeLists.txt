# Benchmarks: energy drift and accuracy (energy_drift/), speed against peers (speed/).
add_subdirectory(energy_drift)
add_subdirectory(speed)
