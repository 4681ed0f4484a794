#pragma once
// GLSL snippets live in shaders/ so they can be read and edited as GLSL. They are read
// at run time from $THERMOSED_SHADER_DIR, else from the source tree's shaders/ folder.
#include <string>

namespace thermosed {

// The text of shaders/<name>, cached after the first read; throws std::runtime_error
// naming the paths tried when the file cannot be found.
const std::string& shaderSource(const std::string& name);

}  // namespace thermosed
