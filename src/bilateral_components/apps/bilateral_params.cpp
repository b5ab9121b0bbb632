// bilateral_params: the components' parameter tables (key, default, range, unit, meaning), as
// --help text or as the markdown docs/components.md carries; --check validates --param
// overrides against them.
#include <cstdio>

#include "bilateral_app/component.hpp"
#include "bilateral_app/param_table.hpp"

namespace app = bilateral::app;

int main(int argc, char** argv) {
  std::string component;
  bool markdown = false;
  std::vector<std::string> checks;
  bilateral::dds::ArgParser p("bilateral_params",
                              "The parameter tables of the components (defaults, ranges, units): one per component.");
  p.option("--component", "NAME", "only this component (default: all)", &component);
  p.flag("--markdown", "markdown tables, as in docs/components.md", &markdown);
  p.option("--check", "COMPONENT.KEY=VALUE", "check an override's component and key (repeatable); exit 2 if bad",
           &checks);
  p.parse(argc, argv);
  return app::run_component("bilateral_params", [&] {
    for (const auto& c : checks) app::check_override(c);
    if (!checks.empty()) return 0;
    for (const auto& name : app::param_components()) {
      if (!component.empty() && name != component) continue;
      const auto& t = app::param_table(name);
      if (markdown)
        std::printf("#### %s\n\n%s\n", name.c_str(), app::params_markdown(t).c_str());
      else
        std::printf("%s\n", app::params_help(t).c_str());
    }
    return 0;
  });
}
