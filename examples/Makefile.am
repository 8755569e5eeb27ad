EXTRA_DIST = EoSTables/get_eos_tables.sh EoSTables/README.md
