#include <celkit/core/json_io.h>

#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include <celkit/core/atomic_write.h>
#include <celkit/core/error.h>

namespace celkit {

nlohmann::json read_json(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string() + ": cannot open file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  try {
    return nlohmann::json::parse(buffer.str());
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(path.string() + ": not valid JSON (byte " + std::to_string(e.byte) + ")");
  } catch (const nlohmann::json::exception& e) {  // a number beyond a double's range, say
    const std::string what = e.what();
    throw InputError(path.string() + ": not valid JSON (" + what.substr(what.find(']') + 2) + ")");
  }
}

void write_json(const std::filesystem::path& path, const nlohmann::json& doc) {
  write_text_atomically(path, doc.dump(2) + "\n");
}

}  // namespace celkit
