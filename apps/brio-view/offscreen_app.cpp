#include "offscreen_app.hpp"

#include "font_atlas.hpp"
#include "frame_sources.hpp"
#include "gl_renderer.hpp"
#include "offscreen_context.hpp"
#include "file_io.hpp"
#include "output_paths.hpp"
#include "run_folder.hpp"
#include "text_values.hpp"
#include "play_log.hpp"
#include "video_writer.hpp"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>
#include <unistd.h>

namespace brio::view {
namespace {

// the frames' names in --frames, each '#' a digit of the frame's number
constexpr const char* frame_name_pattern = "frame_#####.png";

RgbImage grab(OffscreenContext& context) { return {context.width(), context.height(), context.read_rgb()}; }

bool on_terminal() { return isatty(2) != 0 && std::getenv("CI") == nullptr; }

}  // namespace

int run_offscreen(const ViewSession& session, const ViewOptions& o) {
  if (o.png.empty() && o.frames.empty() && o.video.empty()) {
    throw UsageError("--offscreen needs --png FILE, --frames DIR or --video FILE");
  }
  if (!o.video.empty()) {
    const auto ext = std::filesystem::path(o.video).extension();
    if (ext != ".mp4" && ext != ".gif") throw UsageError("--video " + o.video + ": expected a .mp4 or .gif name");
    if (!ffmpeg_available()) {
      throw UsageError("--video needs ffmpeg (Debian: apt-get install ffmpeg); --frames DIR writes PNGs instead");
    }
  }
  if (!o.log.empty() && o.agent.empty()) throw UsageError("--log needs --agent");
  brio::app::require_writable_outputs({{"--png", o.png}, {"--video", o.video}, {"--log", o.log}});
  const std::vector<brio::app::NamedPath> inputs{{"--maze", session.maze_file.string()},
                                                 {"--agent", o.agent},
                                                 {"--trace", o.trace},
                                                 {"--urdf", app::mechanism_input(o.urdf)}};
  brio::app::require_distinct_files(inputs,
                                    {{"--png", o.png}, {"--video", o.video}, {"--frames", o.frames}, {"--log", o.log}});
  // --frames is a folder of this command's frames, replaced whole: absent, or holding only frames of an earlier run
  if (!o.frames.empty()) {
    std::vector<brio::app::NamedPath> keep = inputs;
    keep.insert(keep.end(), {{"--png", o.png}, {"--video", o.video}, {"--log", o.log}});
    brio::app::require_replaceable_folder("--frames", o.frames, {frame_name_pattern}, keep);
  }
  // the play log of the agent's episodes as rendered (the last rendering when there are several)
  std::string log;
  auto agent_source = [&] {
    auto episode = std::shared_ptr<AgentEpisode>(make_agent_episode(session));
    if (!o.log.empty() && episode->whole_board()) {
      throw UsageError("--log: the play log is for one agent; brio play --trace logs a committee's episodes");
    }
    if (!o.log.empty()) {
      log = learning::play_log_header();
      episode->record_to(&log);
    }
    return agent_frames(std::move(episode), o.episodes);
  };
  auto finish = [&] {
    if (!o.log.empty()) brio::app::write_file_atomically(o.log, log);
    return 0;
  };

  // what moves: an agent, a trace, or nothing
  std::optional<FrameSource> source;
  if (!o.agent.empty()) {
    source = agent_source();
  } else if (!o.trace.empty()) {
    source = trace_frames(std::make_shared<TraceReplay>(o.trace, trace_bounds(session)), session.physics.ball_radius);
  }

  const FontAtlas font = load_font_atlas(default_font_path(), 18);
  OffscreenContext context(o.width, o.height);
  GlRenderer renderer(session.mechanism, font);
  renderer.set_maze(session.maze->def());
  const OrbitCamera camera = initial_camera(session, o);

  auto render = [&](const ViewState& v, const HudInfo& h) {
    context.bind();
    renderer.draw(v, camera, o.width, o.height, o.hud ? &h : nullptr);
    return grab(context);
  };

  if (!o.png.empty()) {
    ViewState v = still_view(session, o);
    HudInfo h;
    h.lines.push_back("maze " + session.maze->name());
    if (source) {
      // step the source up to the requested time
      bool any = false;
      for (double t = 0.0; t <= o.at + 1e-9; t += 1.0 / o.fps) any = (*source)(t, v, h) || any;
      if (!any) throw UsageError("--at " + app::shortest_text(o.at) + ": nothing to show at that time");
    }
    write_png(o.png, render(v, h));
    std::printf("wrote %s (%dx%d, %s)\n", o.png.c_str(), o.width, o.height, context.renderer());
    if (o.frames.empty() && o.video.empty()) return finish();
    // the episode starts again from its beginning for the frames or the video
    if (!o.agent.empty()) source = agent_source();
    if (!o.trace.empty())
      source = trace_frames(std::make_shared<TraceReplay>(o.trace, trace_bounds(session)), session.physics.ball_radius);
  }
  if (o.frames.empty() && o.video.empty()) return 0;
  if (!source) throw UsageError("--frames and --video need an --agent or a --trace to animate");

  std::optional<VideoWriter> video;
  if (!o.video.empty()) video.emplace(o.video, o.width, o.height, o.fps);
  std::optional<brio::app::FolderBuilder> frames;
  if (!o.frames.empty()) frames.emplace(o.frames);
  const long long last = static_cast<long long>(std::floor(o.seconds * o.fps));
  long long count = 0;
  for (long long k = 0; k <= last; ++k) {
    ViewState v;
    HudInfo h;
    if (!(*source)(static_cast<double>(k) / o.fps, v, h)) break;
    const RgbImage image = render(v, h);
    if (video) video->add(image);
    if (frames) {
      char name[32];
      std::snprintf(name, sizeof name, "frame_%05lld.png", k);
      const std::vector<std::uint8_t> bytes = encode_png(image);
      frames->add(name, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
    }
    ++count;
    if (on_terminal() && k % 10 == 0) std::fprintf(stderr, "\rrendering frame %lld", k);
  }
  if (on_terminal()) std::fprintf(stderr, "\r\033[K");
  if (video) video->finish();
  if (frames) frames->commit();
  std::printf("rendered %lld frames at %.0f fps%s%s%s%s\n", count, o.fps, o.video.empty() ? "" : " to ",
              o.video.c_str(), o.frames.empty() ? "" : " into ", o.frames.c_str());
  return finish();
}

}  // namespace brio::view
