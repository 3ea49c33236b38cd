#include "detail/shader_program.hpp"

#include <stdexcept>
#include <vector>

#include "detail/glsl_common.hpp"

namespace render::detail {
namespace {

std::string ShaderLog(GLuint shader) {
  GLint length = 0;
  gl::GetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
  std::vector<char> log(static_cast<std::size_t>(length) + 1, '\0');
  gl::GetShaderInfoLog(shader, length, nullptr, log.data());
  return log.data();
}

std::string ProgramLog(GLuint program) {
  GLint length = 0;
  gl::GetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
  std::vector<char> log(static_cast<std::size_t>(length) + 1, '\0');
  gl::GetProgramInfoLog(program, length, nullptr, log.data());
  return log.data();
}

GlObject Compile(const char* name, GLenum stage, const std::string& body) {
  GlObject shader(gl::CreateShader(stage), gl::DeleteShader);
  const std::string source =
      std::string(kGlslCommon) + (stage == GL_FRAGMENT_SHADER ? kGlslFragmentCommon : "") + body;
  const char* text = source.c_str();
  gl::ShaderSource(shader.Get(), 1, &text, nullptr);
  gl::CompileShader(shader.Get());
  GLint ok = GL_FALSE;
  gl::GetShaderiv(shader.Get(), GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    const char* stageName = stage == GL_VERTEX_SHADER ? "vertex" : "fragment";
    throw std::runtime_error(std::string("render: ") + name + " " + stageName +
                             " shader does not compile:\n" + ShaderLog(shader.Get()));
  }
  return shader;
}

void SetSamplerUnit(GLuint program, const char* name, GLint unit) {
  const GLint location = gl::GetUniformLocation(program, name);
  if (location >= 0) gl::Uniform1i(location, unit);
}

// Binds the frame block and shadow samplers; unused ones are compiled away, hence the checks.
void WireResources(GLuint program) {
  const GLuint block = gl::GetUniformBlockIndex(program, "Frame");
  if (block != GL_INVALID_INDEX) gl::UniformBlockBinding(program, block, kFrameBlockBinding);
  gl::UseProgram(program);
  SetSamplerUnit(program, "uShadowMap", kShadowMapUnit);
  SetSamplerUnit(program, "uShadowDepth", kShadowDepthUnit);
  gl::UseProgram(0);
}

}  // namespace

GlObject MakeProgram(const char* name, const std::string& vertexBody,
                     const std::string& fragmentBody) {
  const GlObject vertex = Compile(name, GL_VERTEX_SHADER, vertexBody);
  const GlObject fragment = Compile(name, GL_FRAGMENT_SHADER, fragmentBody);
  GlObject program(gl::CreateProgram(), gl::DeleteProgram);
  gl::AttachShader(program.Get(), vertex.Get());
  gl::AttachShader(program.Get(), fragment.Get());
  gl::LinkProgram(program.Get());
  GLint ok = GL_FALSE;
  gl::GetProgramiv(program.Get(), GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    throw std::runtime_error(std::string("render: ") + name + " program does not link:\n" +
                             ProgramLog(program.Get()));
  }
  WireResources(program.Get());
  gl::ThrowOnError(name);
  return program;
}

}  // namespace render::detail
