#include "tools/report/report.hpp"

namespace swiftlet::report {

void build_report(const std::string&, const nlohmann::json&) {}

}  // namespace swiftlet::report
