#include "bench_draw.hpp"

#include <chrono>
#include <cmath>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "sinew/render/bounds.hpp"
#include "sinew/render/camera.hpp"
#include "sinew/render/context.hpp"
#include "sinew/render/crowd_renderer.hpp"
#include "sinew/render/framing.hpp"
#include "sinew/render/offscreen_target.hpp"
#include "sinew/render/renderer.hpp"

namespace sinew::cli {

struct BenchDraw::State {
  render::HeadlessContext context;
  render::OffscreenTarget target;
  render::Renderer renderer;
  render::CrowdRenderer crowd;
  render::RenderModel model;
  BenchDrawOptions options;
  std::vector<glm::mat4> world_from_model;  // per character
  glm::mat4 clip_from_world{1.0f};
  std::size_t palette_joints = 0;           // every skin's, per character
  std::vector<std::size_t> skin_offset;
};

BenchDraw::BenchDraw(std::unique_ptr<State> state) : state_(std::move(state)) {}
BenchDraw::~BenchDraw() = default;

Result<std::unique_ptr<BenchDraw>> BenchDraw::create(const Asset& asset, const Clip& clip, std::size_t count,
                                                      const BenchDrawOptions& options) {
  auto context = render::HeadlessContext::create();
  if (!context) return context.error();
  auto target = render::OffscreenTarget::create(options.width_px, options.height_px, 1);
  if (!target) return target.error();
  auto renderer = render::Renderer::create();
  if (!renderer) return renderer.error();
  auto crowd = render::CrowdRenderer::create();
  if (!crowd) return crowd.error();
  const render::ModelDesc desc{&asset.skeleton, asset.skins, asset.meshes, asset.materials, asset.images};
  render::RenderModel model = renderer->upload(desc);
  auto state = std::unique_ptr<State>(new State{std::move(*context), std::move(*target), std::move(*renderer),
                                                std::move(*crowd), std::move(model), options, {}, {}, 0, {}});
  for (const Skin& skin : asset.skins) {
    state->skin_offset.push_back(state->palette_joints);
    state->palette_joints += skin.joints.size();
  }
  // A square grid, 1.2 footprints apart, every character facing +Z.
  const render::Bounds one = render::animated_bounds(desc, &clip);
  const glm::vec3 size = one.empty() ? glm::vec3(1.0f) : one.size();
  const float spacing = 1.2f * std::max(size.x, size.z);
  const auto side = static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(count))));
  render::Bounds all;
  for (std::size_t i = 0; i < count; ++i) {
    const glm::vec3 at{spacing * static_cast<float>(i % side), 0.0f, -spacing * static_cast<float>(i / side)};
    state->world_from_model.push_back(glm::translate(glm::mat4(1.0f), at));
    if (!one.empty()) {
      all.extend(one.min + at);
      all.extend(one.max + at);
    }
  }
  const float aspect = static_cast<float>(options.width_px) / static_cast<float>(options.height_px);
  state->clip_from_world = render::frame_bounds(all, aspect, 20.0f, 30.0f).clip_from_world(aspect);
  return std::unique_ptr<BenchDraw>(new BenchDraw(std::move(state)));
}

BenchDrawFrame BenchDraw::draw(std::size_t count, const std::function<std::span<const glm::mat4>(std::size_t)>& palettes_of) {
  State& s = *state_;
  const auto start = std::chrono::steady_clock::now();
  s.target.bind();
  s.renderer.begin_frame(s.options.width_px, s.options.height_px, s.clip_from_world);
  BenchDrawFrame frame;
  if (s.options.separate) {
    std::vector<std::span<const glm::mat4>> palettes(s.skin_offset.size());
    for (std::size_t i = 0; i < count; ++i) {
      const std::span<const glm::mat4> all = palettes_of(i);
      for (std::size_t k = 0; k < palettes.size(); ++k) {
        const std::size_t end = k + 1 < palettes.size() ? s.skin_offset[k + 1] : s.palette_joints;
        palettes[k] = all.subspan(s.skin_offset[k], end - s.skin_offset[k]);
      }
      s.renderer.draw_model(s.model, {}, palettes, s.world_from_model[i]);
    }
    frame.draw_calls = s.renderer.stats().draw_calls;
  } else {
    s.crowd.begin(s.model);
    for (std::size_t i = 0; i < count; ++i) s.crowd.add(s.world_from_model[i], palettes_of(i));
    s.crowd.draw(s.clip_from_world);
    frame.draw_calls = s.crowd.stats().draw_calls;
  }
  render::finish_gl_work();
  frame.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return frame;
}

std::string BenchDraw::renderer_name() const { return render::current_context_info().renderer; }

}  // namespace sinew::cli
