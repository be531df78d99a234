// seekbench-view: an interactive MuJoCo window replaying an episode from its log, with
// play/pause and seek. A separate program (GLFW): nothing else links it.
//
//   seekbench-view DIR --episode ID [--seek S] [--speed X] [--screenshot FILE.png]
//
// Keys: space play/pause, right/left seek 5 s (with shift 30 s), home/end, up/down speed x2/÷2,
// F follow the robot, Esc quit. Mouse: left drag rotates, right drag moves, scroll zooms.

#include <GLFW/glfw3.h>
#include <mujoco/mujoco.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>

#include "eval/replay/replay_scene.h"
#include "sim/video.h"
#include "sim/world.h"

namespace {

using seekbench::eval::ReplayScene;

struct Viewer {
  const mjModel* m{nullptr};
  mjData* d{nullptr};
  mjvCamera cam;
  mjvOption opt;
  mjvScene scn;
  mjrContext con;
  bool playing{true}, follow{true};
  double t{0}, t0{0}, t1{0}, speed{1.0};
  bool left{false}, right{false};
  double last_x{0}, last_y{0};
};

Viewer* g_viewer = nullptr;

void Key(GLFWwindow* window, int key, int, int action, int mods) {
  if (action == GLFW_RELEASE) return;
  Viewer& v = *g_viewer;
  const double jump = (mods & GLFW_MOD_SHIFT) ? 30.0 : 5.0;
  switch (key) {
    case GLFW_KEY_SPACE:
      v.playing = !v.playing;
      break;
    case GLFW_KEY_RIGHT:
      v.t = std::min(v.t1, v.t + jump);
      break;
    case GLFW_KEY_LEFT:
      v.t = std::max(v.t0, v.t - jump);
      break;
    case GLFW_KEY_HOME:
      v.t = v.t0;
      break;
    case GLFW_KEY_END:
      v.t = v.t1;
      break;
    case GLFW_KEY_UP:
      v.speed = std::min(64.0, v.speed * 2);
      break;
    case GLFW_KEY_DOWN:
      v.speed = std::max(1.0 / 16, v.speed / 2);
      break;
    case GLFW_KEY_F:
      v.follow = !v.follow;
      break;
    case GLFW_KEY_ESCAPE:
      glfwSetWindowShouldClose(window, 1);
      break;
    default:
      break;
  }
}

void Button(GLFWwindow* window, int, int, int) {
  Viewer& v = *g_viewer;
  v.left = glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
  v.right = glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS;
  glfwGetCursorPos(window, &v.last_x, &v.last_y);
}

void Move(GLFWwindow* window, double x, double y) {
  Viewer& v = *g_viewer;
  if (!v.left && !v.right) return;
  const double dx = x - v.last_x, dy = y - v.last_y;
  v.last_x = x;
  v.last_y = y;
  int w = 0, h = 0;
  glfwGetWindowSize(window, &w, &h);
  const mjtMouse action = v.right ? mjMOUSE_MOVE_H : mjMOUSE_ROTATE_H;
  mjv_moveCamera(v.m, action, dx / h, dy / h, &v.scn, &v.cam);
}

void Scroll(GLFWwindow*, double, double dy) {
  mjv_moveCamera(g_viewer->m, mjMOUSE_ZOOM, 0, -0.05 * dy, &g_viewer->scn, &g_viewer->cam);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"seekbench-view: replay an episode from its log in an interactive window"};
  std::string dir, episode, screenshot;
  double seek = 0.0, speed = 1.0;
  int width = 1280, height = 800;
  app.add_option("dir", dir, "Results folder (run --out)")
      ->required()
      ->check(CLI::ExistingDirectory);
  app.add_option("--episode", episode, "Episode id, <variant>/<policy>_seed<N>")->required();
  app.add_option("--seek", seek, "Start at this sim time (s)");
  app.add_option("--speed", speed, "Sim seconds per second")->capture_default_str();
  app.add_option("--width", width, "Window width")->capture_default_str();
  app.add_option("--height", height, "Window height")->capture_default_str();
  app.add_option("--screenshot", screenshot,
                 "Draw one frame at --seek into this PNG and exit (for tests and figures)");
  CLI11_PARSE(app, argc, argv);
  try {
    ReplayScene scene(dir, episode, width, height);
    if (!glfwInit()) throw std::runtime_error("cannot initialize GLFW (is there a display?)");
    GLFWwindow* window =
        glfwCreateWindow(width, height, ("seekbench-view: " + episode).c_str(), nullptr, nullptr);
    if (!window) throw std::runtime_error("cannot open a window (is DISPLAY set?)");
    glfwMakeContextCurrent(window);
    glfwSwapInterval(1);
    Viewer v;
    g_viewer = &v;
    v.m = scene.world->model();
    v.d = scene.world->data();
    v.t0 = scene.log.frames.front().stamp_s;
    v.t1 = scene.log.frames.back().stamp_s;
    v.t = std::clamp(seek, v.t0, v.t1);
    v.speed = speed;
    v.playing = screenshot.empty();
    mjv_defaultCamera(&v.cam);
    mjv_defaultOption(&v.opt);
    mjv_defaultScene(&v.scn);
    mjr_defaultContext(&v.con);
    mjv_makeScene(v.m, &v.scn, 4000);
    mjr_makeContext(v.m, &v.con, mjFONTSCALE_100);
    v.cam.type = mjCAMERA_FREE;
    v.cam.distance = 4.0;
    v.cam.elevation = -30;
    v.cam.azimuth = 135;
    glfwSetKeyCallback(window, Key);
    glfwSetMouseButtonCallback(window, Button);
    glfwSetCursorPosCallback(window, Move);
    glfwSetScrollCallback(window, Scroll);
    auto last = std::chrono::steady_clock::now();
    while (!glfwWindowShouldClose(window)) {
      const auto now = std::chrono::steady_clock::now();
      const double dt = std::chrono::duration<double>(now - last).count();
      last = now;
      if (v.playing) v.t = std::min(v.t1, v.t + dt * v.speed);
      seekbench::eval::ApplyReplayState(scene.log.frames[scene.log.FrameAt(v.t)], v.m, v.d);
      if (v.follow) {
        const auto base = scene.world->BasePose();
        v.cam.lookat[0] = base.x_m;
        v.cam.lookat[1] = base.y_m;
        v.cam.lookat[2] = 0.7;
      }
      mjrRect viewport = {0, 0, 0, 0};
      glfwGetFramebufferSize(window, &viewport.width, &viewport.height);
      mjv_updateScene(v.m, v.d, &v.opt, nullptr, &v.cam, mjCAT_ALL, &v.scn);
      mjr_render(viewport, &v.scn, &v.con);
      std::string text;
      for (const auto& line : seekbench::eval::OverlayLines(scene.log, v.t)) text += line + "\n";
      char status[128];
      std::snprintf(status, sizeof(status), "%s  x%g  %s  [%.0f s of %.0f s]",
                    v.playing ? "playing" : "paused", v.speed, v.follow ? "follow" : "free",
                    v.t - v.t0, v.t1 - v.t0);
      mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, text.c_str(), nullptr, &v.con);
      mjr_overlay(mjFONT_NORMAL, mjGRID_BOTTOMLEFT, viewport, status,
                  "space play/pause  left/right seek  up/down speed  F follow  Esc quit", &v.con);
      if (!screenshot.empty()) {
        seekbench::RgbImage img;
        img.width = viewport.width;
        img.height = viewport.height;
        img.data.resize(3 * img.width * img.height);
        mjr_readPixels(img.data.data(), nullptr, viewport, &v.con);
        // OpenGL rows run bottom-up.
        for (int r = 0; r < img.height / 2; ++r) {
          std::swap_ranges(img.data.begin() + 3 * r * img.width,
                           img.data.begin() + 3 * (r + 1) * img.width,
                           img.data.begin() + 3 * (img.height - 1 - r) * img.width);
        }
        seekbench::sim::WritePng(screenshot, img);
        std::cerr << "seekbench-view: wrote " << screenshot << " (" << img.width << "x"
                  << img.height << ", t = " << v.t << " s)\n";
        break;
      }
      glfwSwapBuffers(window);
      glfwPollEvents();
    }
    mjr_freeContext(&v.con);
    mjv_freeScene(&v.scn);
    glfwDestroyWindow(window);
    glfwTerminate();
  } catch (const std::exception& e) {
    std::cerr << "seekbench-view: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
