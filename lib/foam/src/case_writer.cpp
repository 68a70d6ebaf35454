// granvisc foam: assembling the OpenFOAM case in a staged folder (see case_writer.hpp).
#include "granvisc/foam/case_writer.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

#include "granvisc/foam/box.hpp"
#include "granvisc/foam/dictionaries.hpp"
#include "granvisc/foam/plugin_sources.hpp"
#include "granvisc/foam/wedge.hpp"
#include "granvisc/io/files.hpp"

namespace granvisc::foam {

OpenfoamOptions with_defaults(const OpenfoamOptions& o, const collapse::CollapseCase& c) {
    OpenfoamOptions r = o;
    if (r.domain == Domain::slope) r.slope = resolve_slope(o.slope, c.geometry.r0);
    return r;
}

void validate_for_openfoam(const collapse::CollapseCase& c, const OpenfoamOptions& given) {
    const OpenfoamOptions o = with_defaults(given, c);
    validate(o);
    plugin_model_name(c.sand.surface);  // throws for von Mises
    if (o.domain != Domain::slope) {
        collapse::validate(c);
        return;
    }
    // the slope: a cylinder or box column (no ring); the case's domain_r is not used, the
    // domain's length along the slope is (its cells checked as the case's)
    if (c.geometry.shape != collapse::Shape::cylinder)
        throw std::invalid_argument(
            "geometry.shape = ring: the slope domain's column is a cylinder or a box "
            "(geometry.column)");
    validate(o.slope, c.geometry.r0);
    collapse::CollapseCase along = c;
    along.geometry.domain_r = o.slope.length;
    collapse::validate(along);
    const long n = std::lround(o.slope.half_width / c.numerics.cell);
    if (n < 4 || std::fabs(o.slope.half_width / static_cast<double>(n) - c.numerics.cell) >
                     c.numerics.cell_tolerance * c.numerics.cell)
        throw std::invalid_argument("numerics.cell = " + rheology::detail::num(c.numerics.cell) +
                                    " m does not divide the domain length " +
                                    rheology::detail::num(o.slope.half_width) +
                                    " m into whole cells (at least 4): expected domain/n for a whole n");
}

WrittenCase write_case(const collapse::CollapseCase& c, const OpenfoamOptions& given, const std::filesystem::path& dir,
                       bool force, const std::vector<std::pair<std::string, std::string>>& extra_files) {
    validate_for_openfoam(c, given);
    const OpenfoamOptions o = with_defaults(given, c);
    io::check_output_target(dir, force);

    const WedgeMesh mesh = wedge_mesh(c, o);
    const bool wedge = o.domain == Domain::wedge;
    const BoxMesh box = wedge ? BoxMesh{} : box_mesh(c, o);
    std::vector<std::pair<std::string, std::string>> files = {
        {"system/blockMeshDict", wedge ? block_mesh_dict(mesh) : box_block_mesh_dict(box)},
        {"system/controlDict", control_dict(c, o)},
        {"system/fvSchemes", fv_schemes(o)},
        {"system/fvSolution", fv_solution(o)},
        {"system/setFieldsDict", set_fields_dict(c, o)},
        {"system/decomposeParDict", decompose_par_dict(c, o)},
        {"constant/transportProperties", transport_properties(c, o)},
        {"constant/g", gravity(c, o)},
        {"constant/hRef", h_ref(c, o)},
        {"constant/turbulenceProperties", turbulence_properties()},
    };
    // the initial fields: 0.orig/ (Allrun and Allclean restore 0/ from it) and 0/ itself
    std::vector<std::pair<std::string, std::string>> initial = {
        {"U", field_u()}, {"p_rgh", field_p_rgh()}, {"alpha.sand", field_alpha("sand", 0.0, 0.0)}};
    if (o.solver == Solver::multiphase_inter_foam) initial.emplace_back("alpha.air", field_alpha("air", 1.0, 1.0));
    for (const char* folder : {"0/", "0.orig/"})
        for (const auto& [name, text] : initial) files.emplace_back(folder + name, text);
    files.emplace_back("case.foam", case_foam());
    files.emplace_back("Allrun", allrun(c, o));
    files.emplace_back("Allclean", allclean());
    for (std::size_t i = 0; i < plugin_file_count(); ++i)
        files.emplace_back(std::string("plugin/") + plugin_files()[i].path, plugin_files()[i].text);

    for (const auto& f : extra_files) files.push_back(f);
    io::StagedFolder staged(dir, force);
    WrittenCase out;
    for (const auto& [rel, text] : files) {
        io::write_file_atomic(staged.file(rel), text);
        out.files.push_back(rel);
    }
    for (const char* script : {"Allrun", "Allclean"}) {
        namespace fs = std::filesystem;
        fs::permissions(staged.file(script), fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec,
                        fs::perm_options::add);
    }
    std::filesystem::create_directories(staged.file("plugin/lib"));
    staged.commit();

    out.dir = dir;
    out.model = plugin_model_name(c.sand.surface);
    out.solver = rheology::name_of(o.solver);
    out.domain = rheology::name_of(o.domain);
    if (wedge) {
        out.cells_r = mesh.n_r;
        out.cells_z = mesh.n_z;
        out.cells = static_cast<long>(mesh.n_r) * mesh.n_z;
    } else {
        out.cells_x = box.nx;
        out.cells_y = box.ny;
        out.cells_z = box.nz;
        out.cells = box.cells();
    }
    out.wedge_angle = o.wedge_angle;
    out.write_interval = write_interval(c.numerics);
    out.sand_volume = sand_volume_in_mesh(c, o);
    out.sand_volume_wedge = wedge ? out.sand_volume : 0.0;
    return out;
}

}  // namespace granvisc::foam
