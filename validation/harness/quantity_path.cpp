#include "quantity_path.hpp"

#include <cctype>

namespace imra::validation {

const nlohmann::json* find_node(const nlohmann::json& root, const std::string& path, std::string& why) {
  const nlohmann::json* node = &root;
  size_t pos = 0;
  while (pos < path.size()) {
    size_t end = path.find_first_of(".[", pos);
    std::string key = path.substr(pos, end == std::string::npos ? std::string::npos : end - pos);
    if (!key.empty()) {
      if (!node->is_object() || !node->contains(key)) {
        why = "no member '" + key + "' in " + path;
        return nullptr;
      }
      node = &(*node)[key];
    }
    pos = end == std::string::npos ? path.size() : end;
    while (pos < path.size() && path[pos] == '[') {
      size_t close = path.find(']', pos);
      if (close == std::string::npos) {
        why = "unclosed '[' in " + path;
        return nullptr;
      }
      std::string sel = path.substr(pos + 1, close - pos - 1);
      if (!node->is_array()) {
        why = "'" + sel + "' selects from a non-array in " + path;
        return nullptr;
      }
      const bool numeric = !sel.empty() && std::isdigit(static_cast<unsigned char>(sel[0]));
      const nlohmann::json* found = nullptr;
      if (numeric) {
        size_t i = std::stoul(sel);
        if (i < node->size()) found = &(*node)[i];
      } else {
        for (const auto& e : *node)
          if (e.is_object() && e.contains("label") && e["label"] == sel) found = &e;
      }
      if (!found) {
        why = "no element [" + sel + "] in " + path;
        return nullptr;
      }
      node = found;
      pos = close + 1;
    }
    if (pos < path.size() && path[pos] == '.') ++pos;
  }
  return node;
}

std::optional<double> lookup_quantity(const nlohmann::json& root, const std::string& path, std::string& why) {
  const nlohmann::json* node = find_node(root, path, why);
  if (!node) return std::nullopt;
  if (!node->is_number()) {
    why = path + " is not a number" + (node->is_null() ? " (null)" : "");
    return std::nullopt;
  }
  return node->get<double>();
}

std::vector<std::string> expand_wildcard(const nlohmann::json& root, const std::string& path, std::string& why) {
  const size_t star = path.find("[*]");
  if (star == std::string::npos) return {path};
  const nlohmann::json* array = find_node(root, path.substr(0, star), why);
  if (!array || !array->is_array()) {
    if (array) why = path.substr(0, star) + " is not an array";
    return {};
  }
  std::vector<std::string> out;
  for (size_t i = 0; i < array->size(); ++i)
    for (const std::string& rest : expand_wildcard(root, path.substr(0, star) + "[" + std::to_string(i) + "]" +
                                                             path.substr(star + 3), why))
      out.push_back(rest);
  return out;
}

}  // namespace imra::validation
