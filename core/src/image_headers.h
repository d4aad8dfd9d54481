#pragma once
// Guards for the image decoders: the sizes a file declares inside its headers, checked against
// the file itself before OpenImageIO hands the file to a decoder that would allocate them.
#include <filesystem>

namespace celkit {

// Throws InputError naming the file if a PNG chunk or an EXR header attribute declares more
// bytes than the file has left. Other formats, and files too short to say, pass: the decoder
// then says what is wrong with them.
void check_declared_sizes(const std::filesystem::path& path);

}  // namespace celkit
