#include "sim/ascii_render.hpp"

namespace courier {

char delivery_symbol(std::size_t index) {
  if (index < 9) return static_cast<char>('1' + index);
  if (index < 9 + 26) return static_cast<char>('a' + (index - 9));
  return 'D';
}

std::string render(const Grid& grid, const Overlay& overlay, Cell top_left, int width, int height) {
  if (width <= 0 || height <= 0) return {};
  // The window as a canvas; overlays are painted in legend order.
  const auto w = static_cast<std::size_t>(width);
  std::string canvas(static_cast<std::size_t>(height) * w, ' ');
  const auto slot = [&](Cell c) -> char* {
    const Cell local{c.x - top_left.x, c.y - top_left.y};
    if (!grid.in_bounds(c) || local.x < 0 || local.y < 0 || local.x >= width || local.y >= height) {
      return nullptr;
    }
    return &canvas[static_cast<std::size_t>(local.y) * w + static_cast<std::size_t>(local.x)];
  };
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const Cell c{top_left.x + x, top_left.y + y};
      if (char* s = slot(c)) *s = grid.blocked(c) ? '#' : '.';
    }
  }
  for (const Cell c : overlay.path) {
    if (char* s = slot(c)) *s = '*';
  }
  for (std::size_t i = 0; i < overlay.deliveries.size(); ++i) {
    if (char* s = slot(overlay.deliveries[i])) *s = delivery_symbol(i);
  }
  if (overlay.goal) {
    if (char* s = slot(*overlay.goal)) *s = 'G';
  }
  if (overlay.robot) {
    if (char* s = slot(*overlay.robot)) *s = 'R';
  }
  std::string out;
  out.reserve(canvas.size() + static_cast<std::size_t>(height));
  for (int y = 0; y < height; ++y) {
    out.append(canvas, static_cast<std::size_t>(y) * w, w);
    out += '\n';
  }
  return out;
}

std::string render(const Grid& grid, const Overlay& overlay) {
  return render(grid, overlay, {0, 0}, grid.width(), grid.height());
}

}  // namespace courier
