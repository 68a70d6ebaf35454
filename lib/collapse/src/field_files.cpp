#include "granvisc/collapse/field_files.hpp"

#include <cstdio>

#include "granvisc/axisym/vtk.hpp"
#include "granvisc/io/number.hpp"

namespace granvisc::collapse {

CollapseFieldFiles::CollapseFieldFiles(io::StagedFolder& folder, std::string format, std::string title,
                                       bool vtk_at_write_times, double sand_fraction,
                                       std::function<void(const std::string&)> warn)
    : folder_(folder),
      format_(std::move(format)),
      title_(std::move(title)),
      vtk_at_write_times_(vtk_at_write_times),
      sand_fraction_(sand_fraction),
      warn_(std::move(warn)) {}

void CollapseFieldFiles::write(const std::string& model, const axisym::Simulation& sim, const std::string& label,
                               const std::vector<double>* mc, const std::vector<double>* mn) {
    if (!vtk_at_write_times_ && label != "last_good" && label != "interrupted") return;
    std::string name = label;
    for (char& ch : name)
        if (ch == '=') ch = '_';
    if (format_ == "legacy") {
        io::write_file_atomic(folder_.file("vtk/" + model + "_" + name + ".vtk"),
                              axisym::vtk_legacy(sim, title_ + " " + model + " " + label, sand_fraction_, mc, mn));
        return;
    }
    auto& series = pvd_[model];
    char seq[16];
    std::snprintf(seq, sizeof seq, "%03zu", series.size());
    const std::string file = model + "_" + seq + "_" + name + ".vti";
    std::map<std::string, std::size_t> bad;
    io::write_file_atomic(folder_.file("vtk/" + file),
                          axisym::vtk_image_xml(sim, sim.time(), sand_fraction_, mc, mn, &bad));
    series.push_back({sim.time(), file});
    io::write_file_atomic(folder_.file("vtk/" + model + ".pvd"), axisym::pvd_collection(series));
    for (const auto& [field, count] : bad) {
        if (warn_)
            warn_(model + " at t = " + io::significant(sim.time()) + " s: field " + field + " holds " +
                  std::to_string(count) + " non-finite values (written as they are, in vtk/" + file + ")");
        nonfinite_.push_back(io::Record()
                                 .put("model", model)
                                 .put("t", sim.time(), "s")
                                 .put("field", field)
                                 .count("cells", static_cast<long long>(count))
                                 .put("file", "vtk/" + file));
    }
}

std::map<std::string, std::string> CollapseFieldFiles::collections() const {
    std::map<std::string, std::string> c;
    for (const auto& [m, series] : pvd_) c[m] = "vtk/" + m + ".pvd";
    return c;
}

nlohmann::json CollapseFieldFiles::nonfinite_json() const {
    nlohmann::json j = nlohmann::json::array();
    for (const io::Record& r : nonfinite_) j.push_back(r.json());
    return j;
}

void CollapseFieldFiles::restore(const std::map<std::string, std::vector<axisym::PvdEntry>>& series,
                                 const nlohmann::json& nonfinite) {
    pvd_ = series;
    for (const auto& [model, entries] : pvd_)
        io::write_file_atomic(folder_.file("vtk/" + model + ".pvd"), axisym::pvd_collection(entries));
    nonfinite_.clear();
    for (const auto& r : nonfinite)
        nonfinite_.push_back(io::Record()
                                 .put("model", r.at("model").get<std::string>())
                                 .put("t", r.at("t").get<double>(), "s")
                                 .put("field", r.at("field").get<std::string>())
                                 .count("cells", r.at("cells").get<long long>())
                                 .put("file", r.at("file").get<std::string>()));
}

}  // namespace granvisc::collapse
