#include "components/mocap/mocap_params.hpp"

#include <cmath>
#include <cstdlib>

namespace swiftlet::mocap {

namespace {
bool parse_number(const std::string& s, double& out) {
  const auto b = s.find_first_not_of(" \t");
  const auto e = s.find_last_not_of(" \t");
  if (b == std::string::npos) return false;
  const std::string t = s.substr(b, e - b + 1);
  char* end = nullptr;
  out = std::strtod(t.c_str(), &end);
  return end == t.c_str() + t.size() && std::isfinite(out);
}
}  // namespace

std::optional<std::vector<Outage>> parse_outages(const std::string& text) {
  std::vector<Outage> out;
  if (text.find_first_not_of(" \t") == std::string::npos) return out;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const auto comma = text.find(',', pos);
    const std::string item = text.substr(pos, comma == std::string::npos ? std::string::npos : comma - pos);
    const auto colon = item.find(':');
    if (colon == std::string::npos) return std::nullopt;
    Outage o;
    if (!parse_number(item.substr(0, colon), o.start_s) || !parse_number(item.substr(colon + 1), o.length_s)) {
      return std::nullopt;
    }
    if (o.start_s < 0.0 || o.length_s <= 0.0) return std::nullopt;
    out.push_back(o);
    if (comma == std::string::npos) break;
    pos = comma + 1;
  }
  return out;
}

std::string MocapParams::validate() const {
  if (!parse_outages(outages)) {
    return "key 'outages': value '" + outages +
           "' is not a list of start_s:length_s pairs (start >= 0, length > 0), e.g. \"2.0:0.5, 6.0:1.0\"";
  }
  return {};
}

}  // namespace swiftlet::mocap
