// viewer: the article's demo, interactive. A GLFW window drawn by the examples' renderer
// (render::ContextRenderer: the PNG path's passes), a Dear ImGui panel, the jelly_cube scenes
// stepped in real time; the left button grabs a point through the grab spring.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include "app.hpp"

namespace {

std::string glfwError = "unknown error";

void RememberError(int, const char* description) { glfwError = description; }

// Keys pressed since the last frame, unless typed into the panel. Installed before ImGui's
// backend, which calls it after its own.
std::vector<int> pressedKeys;
void OnKey(GLFWwindow*, int key, int, int action, int) {
  if (action == GLFW_PRESS && !ImGui::GetIO().WantCaptureKeyboard) pressedKeys.push_back(key);
}

int NoWindow(const char* what) {
  const char* display = std::getenv("DISPLAY");
  std::cerr << "viewer: cannot open a window: " << what << " (" << glfwError << "; DISPLAY is "
            << (display ? std::string("\"") + display + "\"" : std::string("not set"))
            << "). Run it on a desktop, or under xvfb-run; jelly_cube renders the same scenes "
               "to PNG without a display."
            << std::endl;
  return 1;
}

viewer::Options Parse(int argc, char** argv) {
  CLI::App cli(
      "viewer: the jelly cube, rope and cloth of pointmass, live: grab a point with "
      "the left button, orbit with the right, zoom with the wheel.");
  std::string scene = "cube", algorithm = "velocity-verlet";
  viewer::Options options;
  double dt = 0;
  cli.add_option("--scene", scene, "cube, rope, cloth, cubes or tear")
      ->check(CLI::IsMember({"cube", "rope", "cloth", "cubes", "tear"}))
      ->capture_default_str();
  cli.add_option("-a,--algorithm", algorithm,
                 "euler, euler-cromer, verlet, velocity-verlet or implicit-euler")
      ->check(
          CLI::IsMember({"euler", "euler-cromer", "verlet", "velocity-verlet", "implicit-euler"}))
      ->capture_default_str();
  std::string look = "points";
  cli.add_option("--look", look, "points (points and springs) or skin (the bodies' surfaces)")
      ->check(CLI::IsMember({"points", "skin"}))
      ->capture_default_str();
  cli.add_option("--dt", dt, "Time step [s] (default: automatic)")->check(CLI::PositiveNumber);
  cli.add_option("--settle", options.settle,
                 "Simulated time stepped before the window shows [s], e.g. for the cube to "
                 "come to rest on the floor")
      ->check(CLI::Range(0.0, 60.0));
  cli.add_flag("--paused", options.paused, "Start paused (Space runs it)");
  cli.add_option("--screenshot", options.screenshot, "PNG written on F2 and at exit")
      ->capture_default_str();
  cli.add_option("--exit-after-frames", options.exitAfterFrames,
                 "Close after this many frames (for tests)");
  cli.add_option("--record", options.record,
                 "Write every frame to DIR/frame_00000.png, ..., stepping 1/30 s a frame (to make "
                 "a video that plays in real time at 30 fps)")
      ->check(CLI::ExistingDirectory);
  cli.add_option("--print-point", options.printPoints,
                 "Print where these points are on the first frame (for tests)");
  cli.parse(argc, argv);
  options.settings = jelly::DefaultSettings(*jelly::SceneFromName(scene));
  options.settings.algorithm = *pointmass::AlgorytmZNazwy(algorithm);
  options.settings.timeStep = dt;
  options.look = look == "skin" ? jelly::Look::Skin : jelly::Look::Points;
  return options;
}

// ImGui's input as the app wants it: framebuffer pixels from the top left.
viewer::Input ReadInput(GLFWwindow* window, double seconds, Eigen::Vector2f& lastMouse) {
  const ImGuiIO& io = ImGui::GetIO();
  int windowWidth = 1, framebufferWidth = 1, h = 1;
  glfwGetWindowSize(window, &windowWidth, &h);
  glfwGetFramebufferSize(window, &framebufferWidth, &h);
  const float scale = static_cast<float>(framebufferWidth) / static_cast<float>(windowWidth);
  viewer::Input input;
  double x = 0, y = 0;
  glfwGetCursorPos(window, &x, &y);
  input.mouse = Eigen::Vector2f(static_cast<float>(x), static_cast<float>(y)) * scale;
  input.mouseDelta = input.mouse - lastMouse;
  lastMouse = input.mouse;
  input.leftDown = glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
  input.rightDown = glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS;
  input.leftPressed = ImGui::IsMouseClicked(ImGuiMouseButton_Left);
  input.leftReleased = ImGui::IsMouseReleased(ImGuiMouseButton_Left);
  input.wheel = io.MouseWheel;
  input.uiWantsMouse = io.WantCaptureMouse;
  input.seconds = seconds;
  return input;
}

}  // namespace

int main(int argc, char** argv) {
  viewer::Options options;
  try {
    options = Parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return CLI::App().exit(e);
  }
  glfwSetErrorCallback(RememberError);
  if (!glfwInit()) return NoWindow("GLFW could not start");
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  GLFWwindow* window = glfwCreateWindow(1280, 720, "pointmass viewer", nullptr, nullptr);
  if (window == nullptr) {
    glfwTerminate();
    return NoWindow("no OpenGL 3.3 core window");
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(1);  // vsync
  int status = 0;
  try {
    render::ContextRenderer renderer(glfwGetProcAddress);
    viewer::App app(options, std::cout);
    glfwSetKeyCallback(window, OnKey);
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini beside the user's files
    ImGui_ImplGlfw_InitForOpenGL(window, true);
    ImGui_ImplOpenGL3_Init("#version 330 core");
    std::cout << "viewer: " << options.settings.points << " points a side, "
              << pointmass::NazwaAlgorytmu(options.settings.algorithm) << "; ready" << std::endl;
    Eigen::Vector2f lastMouse = Eigen::Vector2f::Zero();
    double last = glfwGetTime();
    long frames = 0;
    while (!glfwWindowShouldClose(window) && !app.WantsToQuit()) {
      glfwPollEvents();
      int width = 1, height = 1;
      glfwGetFramebufferSize(window, &width, &height);
      if (width < 1 || height < 1) {  // minimised: nothing to draw, nothing to step
        glfwWaitEventsTimeout(0.1);
        last = glfwGetTime();
        continue;
      }
      ImGui_ImplOpenGL3_NewFrame();
      ImGui_ImplGlfw_NewFrame();
      ImGui::NewFrame();
      for (int key : pressedKeys) app.Key(key);
      pressedKeys.clear();
      const double now = glfwGetTime();
      const double seconds = options.record.empty() ? std::min(now - last, 0.25) : 1.0 / 30;
      last = now;
      const viewer::Input input = ReadInput(window, seconds, lastMouse);
      const render::Scene frame = app.Frame(input, width, height);
      const auto drawStart = std::chrono::steady_clock::now();
      renderer.Draw(frame, width, height);
      app.NoteRendering(
          std::chrono::duration<double>(std::chrono::steady_clock::now() - drawStart).count());
      app.Panel();
      ImGui::Render();
      ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
      if (!options.record.empty()) {
        char name[32];
        std::snprintf(name, sizeof name, "/frame_%05ld.png", frames);
        render::WritePng(renderer.ReadBackBuffer(width, height), options.record + name);
      }
      const bool lastFrame = ++frames == options.exitAfterFrames;
      if (app.WantsScreenshot() || lastFrame || app.WantsToQuit()) {
        render::WritePng(renderer.ReadBackBuffer(width, height), app.ScreenshotPath());
        std::cout << "wrote " << app.ScreenshotPath() << std::endl;
      }
      glfwSwapBuffers(window);
      if (lastFrame) break;
    }
    app.PrintState("exit");
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
  } catch (const std::exception& e) {
    std::cerr << "viewer: " << e.what() << std::endl;
    status = 1;
  }
  glfwDestroyWindow(window);
  glfwTerminate();
  return status;
}
