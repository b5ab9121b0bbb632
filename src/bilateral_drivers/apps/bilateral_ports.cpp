// bilateral_ports: what every node reads and writes, from the node classes' own port
// declarations (nothing else writes it down): the table docs/components.md carries, or JSON.
#include <cstdio>

#include "bilateral_app/component.hpp"
#include "bilateral_drivers/driver_params.hpp"
#include "bilateral_drivers/node_catalog.hpp"

int main(int argc, char** argv) {
  bool markdown = false, driver_parameters = false;
  std::string dds_topics_of, ns;
  bilateral::dds::ArgParser p("bilateral_ports",
                              "The ports of every node (components and drivers) from their declarations: the topics\n"
                              "each subscribes and publishes, its start-up and tick, its run-time parameters.");
  p.flag("--markdown", "the markdown table of docs/components.md (default: one JSON line per node)", &markdown);
  p.flag("--driver-parameters",
         "the drivers' parameter tables (their options and read-only parameters), as in docs/hardware.md",
         &driver_parameters);
  p.option("--dds-topics", "NODE",
           "the DDS topics NODE publishes and subscribes (one 'publish TOPIC' or 'subscribe TOPIC' per line): its\n"
           "declared ports, its ROS 2 graph announcement and, for a node with parameters, its parameter\n"
           "services and events; what launch_scripts/keystore.sh grants it",
           &dds_topics_of);
  p.option("--ns", "NAMESPACE", "with --dds-topics: the node's ROS namespace (default: none)", &ns);
  p.parse(argc, argv);
  if (!dds_topics_of.empty()) {
    const auto topics = bilateral::drivers::dds_topics(dds_topics_of, ns);
    if (topics.publish.empty()) {
      std::fprintf(stderr, "bilateral_ports: no node '%s' (see bilateral_ports)\n", dds_topics_of.c_str());
      return 2;
    }
    for (const auto& t : topics.publish) std::printf("publish %s\n", t.c_str());
    for (const auto& t : topics.subscribe) std::printf("subscribe %s\n", t.c_str());
    return 0;
  }
  if (driver_parameters) {
    std::printf("%s", bilateral::drivers::driver_params_markdown().c_str());
    return 0;
  }
  if (markdown) {
    std::printf("%s", bilateral::drivers::ports_markdown().c_str());
    return 0;
  }
  auto list = [](const std::vector<std::string>& v) {
    std::string s = "[";
    for (const auto& x : v) s += (s.size() > 1 ? ",\"" : "\"") + x + "\"";
    return s + "]";
  };
  for (const auto& l : bilateral::drivers::all_port_lists()) {
    std::printf("{\"node\":\"%s\",\"subscribes\":%s,\"publishes\":%s,\"startup\":%s,\"tick\":%s,\"parameters\":%s}\n",
                l.node.c_str(), list(l.inputs).c_str(), list(l.outputs).c_str(), l.has_startup ? "true" : "false",
                l.has_tick ? "true" : "false", list(l.parameters).c_str());
  }
  return 0;
}
