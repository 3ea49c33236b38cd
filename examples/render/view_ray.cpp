// ViewRay and ProjectToImage: the renderer's own camera (detail::LookAt, detail::Perspective)
// run forwards and backwards, so that what a viewer picks is what the image shows.
#include <cmath>

#include "detail/view_math.hpp"
#include "renderer.hpp"

namespace render {
namespace {

float Aspect(int width, int height) {
  return static_cast<float>(width) / static_cast<float>(height);
}

}  // namespace

Eigen::Vector3f ViewRay(const Camera& camera, float x, float y, int width, int height) {
  const Eigen::Matrix4f view = detail::LookAt(camera.eye, camera.target, camera.up);
  const float tanHalf = std::tan(0.5f * camera.fovYDegrees * detail::kDegrees);
  const float ndcX = 2.f * x / static_cast<float>(width) - 1.f;
  const float ndcY = 1.f - 2.f * y / static_cast<float>(height);
  // Eye space looks down -z; its axes are the rows of the view matrix in the world.
  const Eigen::Vector3f eyeDirection(ndcX * tanHalf * Aspect(width, height), ndcY * tanHalf, -1.f);
  return (view.block<3, 3>(0, 0).transpose() * eyeDirection).normalized();
}

bool ProjectToImage(const Camera& camera, const Eigen::Vector3f& point, int width, int height,
                    Eigen::Vector2f& pixel) {
  const Eigen::Matrix4f view = detail::LookAt(camera.eye, camera.target, camera.up);
  // Near and far planes do not move a point across the image: any pair will do.
  const Eigen::Matrix4f projection = detail::Perspective(camera.fovYDegrees * detail::kDegrees,
                                                         Aspect(width, height), 0.01f, 100.f);
  const Eigen::Vector4f clip = projection * view * point.homogeneous();
  if (!(clip.w() > 0.f)) return false;
  pixel = Eigen::Vector2f((clip.x() / clip.w() + 1.f) * 0.5f * static_cast<float>(width),
                          (1.f - clip.y() / clip.w()) * 0.5f * static_cast<float>(height));
  return true;
}

}  // namespace render
