# SPDX-License-Identifier: LGPL-3.0-or-later
nobase_dist_doc_DATA = architecture.md parameters.md tables.md tillotson.md table_families.md \
  hdf5_io.md sph.md gravity.md materials.md planets.md swift.md functions.md python.md \
  img/planets-earth_like.png img/giant_impact.png img/gravity-cost.png img/driver_scaling.png \
  benchmarks-accuracy.md benchmarks-accuracy.tsv \
  benchmarks-speed.md stress.md benchmarks.md benchmarks-error.tsv benchmarks-error.txt benchmarks-resampled.txt \
  img/benchmarks-error-hm80-median.png img/benchmarks-error-hm80.png \
  img/benchmarks-error-ideal_gas-median.png img/benchmarks-error-ideal_gas.png \
  img/benchmarks-error-sesame-median.png img/benchmarks-error-sesame.png \
  img/benchmarks-error-tillotson-median.png img/benchmarks-error-tillotson.png
nobase_dist_doc_DATA += stability.md stability-square-ideal.tsv stability-square-planetary.tsv \
  stability-slab.tsv img/stability-square-ideal.png img/stability-square-planetary.png \
  img/stability-slab.png benchmarks-driver.md benchmarks-driver.tsv img/benchmarks-driver.png
