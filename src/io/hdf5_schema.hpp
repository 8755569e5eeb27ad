/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit: the HDF5 layout of SWIFT-style initial conditions and snapshots.
 *
 * Every group, dataset and attribute name that eoskit reads or writes is named
 * here and nowhere else (the reader, the writer and the tests use these
 * constants).  Each particle field carries its SWIFT unit exponents, so a
 * reader converts it from the file's /Units and a writer records them in the
 * "U_M exponent", ... attributes that h5py and swiftsimio users read. */
#ifndef EOSKIT_IO_HDF5_SCHEMA_HPP
#define EOSKIT_IO_HDF5_SCHEMA_HPP

#include <array>

#include "adiabatic_index.h"
#include "eoskit_config.h"

namespace eoskit::io::schema {

/* ---- Groups ----------------------------------------------------------- */
namespace group {
inline constexpr const char *header = "Header";
inline constexpr const char *units = "Units";        /* the file's units, in cgs */
inline constexpr const char *gas = "PartType0";      /* the only particle type eoskit uses */
inline constexpr const char *type_prefix = "PartType"; /* PartType<N>, for messages */
inline constexpr const char *parameters = "Parameters"; /* "Section:key" -> value strings */
inline constexpr const char *cosmology = "Cosmology";   /* written: a non-cosmological run */
/* Written only, as SWIFT writes them (swiftsimio reads what it finds). */
inline constexpr const char *code = "Code";                      /* code, compiler, libraries */
inline constexpr const char *internal_code_units = "InternalCodeUnits"; /* = /Units */
inline constexpr const char *physical_constants = "PhysicalConstants"; /* CGS/, InternalUnits/ */
inline constexpr const char *constants_cgs = "CGS";
inline constexpr const char *constants_internal = "InternalUnits";
inline constexpr const char *subgrid_scheme = "SubgridScheme";   /* every model "None" */
inline constexpr const char *named_columns = "NamedColumns";     /* empty */
inline constexpr const char *recording_triggers = "RecordingTriggers"; /* empty */
inline constexpr const char *unused_parameters = "UnusedParameters"; /* keys the run did not read */
inline constexpr const char *gas_particles = "GasParticles";     /* soft link to /PartType0 */
/* Filled by the driver (io::MetaGroup, SWIFT's attribute names there). */
inline constexpr const char *hydro_scheme = "HydroScheme";
inline constexpr const char *gravity_scheme = "GravityScheme";
inline constexpr const char *policy = "Policy";
}  // namespace group

/* ---- /Code attributes (written; SWIFT's names) ------------------------ */
namespace code {
inline constexpr const char *code = "Code";
inline constexpr const char *version = "Code Version";
inline constexpr const char *compiler_name = "Compiler Name";
inline constexpr const char *compiler_version = "Compiler Version";
inline constexpr const char *git_branch = "Git Branch";
inline constexpr const char *git_revision = "Git Revision";
inline constexpr const char *git_date = "Git Date";
inline constexpr const char *mpi_library = "MPI library";
inline constexpr const char *hdf5_version = "HDF5 library version";
inline constexpr const char *gsl_version = "GSL library version";
inline constexpr const char *fftw_version = "FFTW library version";
}  // namespace code

/* SubgridScheme's models, each "None". */
inline constexpr std::array<const char *, 5> subgrid_models = {
    "Chemistry Model", "Cooling Model", "Entropy floor", "Feedback Model", "Tracers"};

/* ---- /Header attributes --------------------------------------------- */
namespace header {
/* Read and written. */
inline constexpr const char *box_size = "BoxSize";            /* scalar or 3 doubles, U_L */
inline constexpr const char *num_part_total = "NumPart_Total"; /* 6 or 7 (written: 7 uint) */
inline constexpr const char *num_part_high_word = "NumPart_Total_HighWord"; /* idem */
inline constexpr const char *flag_entropy_ics = "Flag_Entropy_ICs"; /* first entry: gas */
inline constexpr const char *dimension = "Dimension";         /* optional on read */
inline constexpr const char *time = "Time";                   /* optional on read, U_t */
inline constexpr const char *periodic = "Periodic";           /* optional on read, 0/1 */
inline constexpr const char *num_files_per_snapshot = "NumFilesPerSnapshot"; /* must be 1 */
/* Written only. */
inline constexpr const char *num_part_this_file = "NumPart_ThisFile"; /* 7 long long */
inline constexpr const char *num_part_types = "NumPartTypes";
inline constexpr const char *mass_table = "MassTable";
inline constexpr const char *scale_factor = "Scale-factor";
inline constexpr const char *redshift = "Redshift";
inline constexpr const char *code = "Code";
inline constexpr const char *code_value = "eoskit";
inline constexpr const char *code_version = "Code Version";
inline constexpr const char *run_name = "RunName";
inline constexpr const char *run_name_default = "eoskit";
inline constexpr const char *output_type = "OutputType";
inline constexpr const char *output_type_value = "FullVolume";
inline constexpr const char *equation_of_state = "Equation of state";
inline constexpr const char *adiabatic_index = "Adiabatic index";
inline constexpr const char *can_have_types = "CanHaveTypes";     /* 7 int: 1 for gas */
inline constexpr const char *initial_mass_table = "InitialMassTable"; /* 7 doubles */
inline constexpr const char *select_output = "SelectOutput";
inline constexpr const char *select_output_value = "Default";
inline constexpr const char *shift = "Shift";                     /* 3 doubles, 0 */
inline constexpr const char *snapshot_date = "SnapshotDate";      /* "%H:%M:%S %Y-%m-%d %Z" */
inline constexpr const char *system = "System";                   /* the host name */
inline constexpr const char *this_file = "ThisFile";
inline constexpr const char *time_base_dt = "TimeBase_dt";        /* 0: no integer time line */
inline constexpr const char *time_base_dloga = "TimeBase_dloga";
inline constexpr const char *total_number_of_particles = "TotalNumberOfParticles"; /* 7 long long */
inline constexpr const char *virtual_file = "Virtual";
inline constexpr const char *part_type_names = "PartTypeNames";   /* dataset of 7 strings */
inline constexpr std::array<const char *, 7> part_type_name_values = {
    "Gas", "DM", "DMBackground", "Sink", "Stars", "BH", "Neutrino"};
/* SWIFT's number of particle types (gas, DM, DM background, sinks, stars,
 * black holes, neutrinos); files with 6 entries (Gadget) are read too. */
inline constexpr int num_types_written = 7;
inline constexpr int num_types_gadget = 6;
}  // namespace header

/* The parameter recording the run's name (SWIFT's key). */
inline constexpr const char *run_name_parameter = "MetaData:run_name";

/* ---- Attributes of /PartType0 (written) ------------------------------ */
namespace part_type {
inline constexpr const char *number_of_fields = "NumberOfFields";
inline constexpr const char *number_of_particles = "NumberOfParticles";
inline constexpr const char *total_number_of_particles = "TotalNumberOfParticles";
}  // namespace part_type

/* ---- /Cells: SWIFT's top-level cells (written by snapshots) ----------- */
namespace cells {
inline constexpr const char *group = "Cells";
inline constexpr const char *centres = "Centres";             /* (cells, 3) float64 */
inline constexpr const char *counts = "Counts";               /* group: PartType0 int64 */
inline constexpr const char *offsets = "OffsetsInFile";       /* group: PartType0 int64 */
inline constexpr const char *files = "Files";                 /* group: PartType0 int32 */
inline constexpr const char *min_positions = "MinPositions";  /* group: PartType0 (cells, 3) */
inline constexpr const char *max_positions = "MaxPositions";
inline constexpr const char *meta_data = "Meta-data";         /* group of the attributes: */
inline constexpr const char *dimension = "dimension";         /* int32[3] cells per side */
inline constexpr const char *nr_cells = "nr_cells";           /* int32[1] */
inline constexpr const char *size = "size";                   /* float64[3] cell widths */
/* SWIFT's key and default for the number of top-level cells per side. */
inline constexpr const char *max_top_level_cells_parameter = "Scheduler:max_top_level_cells";
inline constexpr long max_top_level_cells_default = 12;
inline constexpr long max_top_level_cells_written = 256; /* 1.7e7 cells at most */
}  // namespace cells

/* ---- /Cosmology attributes (written) --------------------------------- */
namespace cosmology {
inline constexpr const char *cosmological_run = "Cosmological run";
}

/* ---- /Units attributes: the five base units, in cgs ------------------ */
namespace units {
inline constexpr const char *mass = "Unit mass in cgs (U_M)";
inline constexpr const char *length = "Unit length in cgs (U_L)";
inline constexpr const char *time = "Unit time in cgs (U_t)";
inline constexpr const char *current = "Unit current in cgs (U_I)";
inline constexpr const char *temperature = "Unit temperature in cgs (U_T)";
inline constexpr std::array<const char *, 5> all = {mass, length, time, current, temperature};
}  // namespace units

/* ---- Attributes of every particle dataset (written) ------------------ */
namespace dataset_attr {
inline constexpr std::array<const char *, 5> unit_exponents = {
    "U_M exponent", "U_L exponent", "U_t exponent", "U_I exponent", "U_T exponent"};
inline constexpr const char *h_scale_exponent = "h-scale exponent";
inline constexpr const char *a_scale_exponent = "a-scale exponent";
inline constexpr const char *conversion_factor =
    "Conversion factor to CGS (not including cosmological corrections)";
inline constexpr const char *physical_conversion_factor =
    "Conversion factor to physical CGS (including cosmological corrections)";
inline constexpr const char *description = "Description";
inline constexpr const char *expression = "Expression for physical CGS units";
inline constexpr const char *lossy_filter = "Lossy compression filter";  /* "None" */
inline constexpr const char *convertible = "Property can be converted to comoving"; /* uint8 */
inline constexpr const char *stored_physical = "Value stored as physical";          /* uint8 */
}  // namespace dataset_attr

/* ---- Particle fields (/PartType0) ------------------------------------ */

/* Powers of U_M, U_L, U_t, U_I, U_T (the order of units::all). */
using UnitExponents = std::array<double, 5>;

/* Units of the converted /Header attributes. */
namespace header {
inline constexpr UnitExponents box_size_units = {0., 1., 0., 0., 0.};
inline constexpr UnitExponents time_units = {0., 0., 1., 0., 0.};
}  // namespace header

enum class Kind { real, integer };

struct Field {
  const char *name;      /* written; accepted on read */
  const char *alt_name;  /* also accepted on read (SWIFT's IC spelling), or nullptr */
  int columns;           /* 1 (N or N x 1 on read) or 3 (N x 3) */
  Kind kind;
  UnitExponents units;
  double a_scale;        /* SWIFT's a-scale exponent (comoving -> physical) */
  const char *description;
};

/* SWIFT's entropy variable: the physical specific entropy in the planetary
 * module, the entropic function A = P / rho^gamma otherwise (eoskit's
 * gas_entropy_from_internal_energy in each build). */
#if defined(EOS_PLANETARY)
inline constexpr UnitExponents entropy_units = {0., 2., -2., 0., -1.};
inline constexpr const char *entropy_description =
    "Specific entropies of the particles (gas_entropy_from_internal_energy)";
#else
inline constexpr UnitExponents entropy_units = {1. - hydro_gamma_d, 3. * hydro_gamma_d - 1.,
                                                -2., 0., 0.};
inline constexpr const char *entropy_description =
    "Entropic functions A = P / rho^gamma of the particles "
    "(gas_entropy_from_internal_energy)";
#endif

namespace field {
inline constexpr Field coordinates{"Coordinates", nullptr, 3, Kind::real,
                                   {0., 1., 0., 0., 0.}, 1.,
                                   "Co-moving positions of the particles"};
inline constexpr Field velocities{"Velocities", nullptr, 3, Kind::real,
                                  {0., 1., -1., 0., 0.}, 0.,
                                  "Peculiar velocities of the particles"};
inline constexpr Field masses{"Masses", nullptr, 1, Kind::real,
                              {1., 0., 0., 0., 0.}, 0., "Masses of the particles"};
inline constexpr Field smoothing_lengths{"SmoothingLengths", "SmoothingLength", 1, Kind::real,
                                         {0., 1., 0., 0., 0.}, 1.,
                                         "Co-moving smoothing lengths of the particles"};
inline constexpr Field internal_energies{"InternalEnergies", "InternalEnergy", 1, Kind::real,
                                         {0., 2., -2., 0., 0.}, -3. * (hydro_gamma_d - 1.),
                                         "Specific internal energies of the particles"};
inline constexpr Field particle_ids{"ParticleIDs", nullptr, 1, Kind::integer,
                                    {0., 0., 0., 0., 0.}, 0.,
                                    "Unique IDs of the particles"};
inline constexpr Field densities{"Densities", "Density", 1, Kind::real,
                                 {1., -3., 0., 0., 0.}, -3.,
                                 "Co-moving mass densities of the particles"};
inline constexpr Field pressures{"Pressures", nullptr, 1, Kind::real,
                                 {1., -1., -2., 0., 0.}, -3. * hydro_gamma_d,
                                 "Pressures of the particles (from the equation of state)"};
inline constexpr Field entropies{"Entropies", nullptr, 1, Kind::real,
                                 entropy_units, 0., entropy_description};
inline constexpr Field temperatures{"Temperatures", nullptr, 1, Kind::real,
                                    {0., 0., 0., 0., 1.}, 0.,
                                    "Temperatures of the particles (from the equation of state)"};
inline constexpr Field material_ids{"MaterialIDs", nullptr, 1, Kind::integer,
                                    {0., 0., 0., 0., 0.}, 0.,
                                    "Material IDs of the particles (SWIFT's planetary IDs)"};
/* Written only, when self-gravity is on (SWIFT's name and units). */
inline constexpr Field potentials{"Potentials", nullptr, 1, Kind::real,
                                  {0., 2., -2., 0., 0.}, -1.,
                                  "Gravitational potentials of the particles (softened, "
                                  "self excluded)"};
/* Written only: 0 inside the material's table, else bits 1, 2: density
 * below, above; 4, 8: u below, above; 16: material not loaded. */
inline constexpr Field out_of_table_flags{
    "OutOfTableFlags", nullptr, 1, Kind::integer, {0., 0., 0., 0., 0.}, 0.,
    "Where (density, u) lies against the material's table "
    "(gas_out_of_table_from_internal_energy): 0 inside, else bits 1 density below, 2 density "
    "above, 4 u below, 8 u above, 16 material not loaded"};
}  // namespace field

}  // namespace eoskit::io::schema

#endif /* EOSKIT_IO_HDF5_SCHEMA_HPP */
