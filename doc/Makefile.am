dist_doc_DATA = architecture.md parameters.md tables.md tillotson.md hdf5_io.md
