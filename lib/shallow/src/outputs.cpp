// granvisc shallow: the output folder (see outputs.hpp).
#include "granvisc/shallow/outputs.hpp"

#include <cmath>

#include "granvisc/io/document.hpp"
#include "granvisc/io/files.hpp"
#include "granvisc/shallow/profile_figures.hpp"

namespace granvisc::shallow {

std::vector<std::string> output_files(const std::vector<ProfileRun>& runs) {
    std::vector<std::string> files = {"summary.json", "profiles.json"};
    for (const ProfileRun& run : runs) files.push_back(profile_csv_name(run));
    const bool one_d = !runs.empty() && !std::isfinite(runs.front().eps);
    if (one_d) files.push_back("velocity.svg");
    else
        for (const ProfileRun& run : runs) files.push_back(lode_map_name(run));
    return files;
}

void add_output(nlohmann::json& doc, const std::string& folder, const std::vector<ProfileRun>& runs) {
    doc["output"] = {{"folder", folder}, {"files", output_files(runs)}};
}

void write_output_folder(const std::string& folder, bool force, const nlohmann::json& summary,
                         const std::vector<ProfileRun>& runs, const OutputContext& ctx, const scene::Resolution& r) {
    io::StagedFolder out(folder, force);
    io::write_file_atomic(out.file("summary.json"), summary.dump(2) + "\n");
    io::write_file_atomic(out.file("profiles.json"),
                          io::described(profiles_record(runs, *ctx.layer), "shallow-profiles", r.scene).dump(1) + "\n");
    for (const ProfileRun& run : runs)
        io::write_file_atomic(out.file(profile_csv_name(run)), profile_csv(run, *ctx.layer));
    const bool one_d = !runs.empty() && !std::isfinite(runs.front().eps);
    if (one_d) {
        io::write_file_atomic(out.file("velocity.svg"), velocity_svg(runs, ctx.error_max, *ctx.layer));
    } else {
        for (const ProfileRun& run : runs)
            io::write_file_atomic(out.file(lode_map_name(run)), lode_map_svg(run, *ctx.layer, ctx.flow_floor));
    }
    out.commit();
}

}  // namespace granvisc::shallow
