dist_doc_DATA = architecture.md parameters.md tables.md tillotson.md table_families.md \
  hdf5_io.md sph.md materials.md \
  benchmarks-accuracy.md benchmarks-accuracy.tsv \
  benchmarks-speed.md stress.md
