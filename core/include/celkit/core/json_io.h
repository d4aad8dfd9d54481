#pragma once
// Reading and writing JSON documents (nlohmann::json) with celkit's error policy.
#include <filesystem>

#include <nlohmann/json_fwd.hpp>

namespace celkit {

// Parses a JSON file. Throws InputError naming the file if it is missing or not valid JSON.
nlohmann::json read_json(const std::filesystem::path& path);

// Writes `doc` atomically, pretty-printed with two-space indentation and a final newline.
void write_json(const std::filesystem::path& path, const nlohmann::json& doc);

}  // namespace celkit
