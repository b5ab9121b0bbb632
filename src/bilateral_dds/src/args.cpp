#include "bilateral_dds/args.hpp"

#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace bilateral::dds {

ArgParser::ArgParser(std::string program, std::string description)
    : program_(std::move(program)), description_(std::move(description)) {}

void ArgParser::option(const std::string& name, const std::string& metavar, const std::string& help,
                       std::string* target) {
  opts_.push_back({name, metavar, help, [target](const std::string& v) {
                     *target = v;
                     return std::string();
                   }});
}

void ArgParser::option(const std::string& name, const std::string& metavar, const std::string& help, double* target) {
  opts_.push_back({name, metavar, help, [target](const std::string& v) {
                     char* end = nullptr;
                     const double d = std::strtod(v.c_str(), &end);
                     if (end == v.c_str() || *end != '\0') return std::string("not a number");
                     *target = d;
                     return std::string();
                   }});
}

void ArgParser::option(const std::string& name, const std::string& metavar, const std::string& help, int* target) {
  opts_.push_back({name, metavar, help, [target](const std::string& v) {
                     char* end = nullptr;
                     const long d = std::strtol(v.c_str(), &end, 10);
                     if (end == v.c_str() || *end != '\0') return std::string("not an integer");
                     *target = static_cast<int>(d);
                     return std::string();
                   }});
}

void ArgParser::option(const std::string& name, const std::string& metavar, const std::string& help,
                       std::vector<std::string>* target) {
  opts_.push_back({name, metavar, help, [target](const std::string& v) {
                     target->push_back(v);
                     return std::string();
                   }});
}

void ArgParser::option(const std::string& name, const std::string& metavar, const std::string& help,
                       std::function<std::string(const std::string&)> check) {
  opts_.push_back({name, metavar, help, std::move(check)});
}

void ArgParser::epilog(const std::string& text) { epilog_ = text; }

void ArgParser::flag(const std::string& name, const std::string& help, bool* target) {
  Opt o{name, "", help, [target](const std::string&) {
          *target = true;
          return std::string();
        }};
  o.is_flag = true;
  opts_.push_back(o);
}

void ArgParser::positional(const std::string& metavar, const std::string& help, std::string* target, bool required) {
  pos_.push_back({metavar, help, target, required});
}

void ArgParser::dds_options(NodeOptions* o) {
  option("--profile", "NAME",
         "DDS participant profile in the profiles file (default: " + o->profile +
             "; others: localhost_shm, lan, discovery_client, static_peers)",
         &o->profile);
  option("--profiles-file", "PATH",
         "Fast DDS XML profiles file (default: $BILATERAL_DDS_PROFILES or " + default_profiles_file() + ")",
         &o->profiles_file);
  option("--domain", "ID", "DDS domain id 0..232 (default: $ROS_DOMAIN_ID or 0)", &o->domain_id);
  option("--ns", "NAMESPACE", "ROS namespace prepended to every topic (default: none)", &o->ns);
  option("--name", "NAME", "participant name (default: " + o->name + ")", &o->name);
  option("--stats", "FILE",
         "write the exit statistics here as JSON: samples written and received per topic, losses "
         "detected from writer sequence numbers (default: none)",
         &o->stats_file);
  option("--secure", "KEYSTORE",
         "DDS Security with this SROS2-layout keystore (launch_scripts/keystore.sh): authentication and access "
         "control (default: $ROS_SECURITY_KEYSTORE when ROS_SECURITY_ENABLE=true; else unsecured)",
         &o->security.keystore);
  option("--identity", "ENCLAVE",
         "the keystore enclave (identity and permissions) to run as (default: $ROS_SECURITY_ENCLAVE_OVERRIDE or "
         "/<participant name>)",
         &o->security.enclave);
  flag("--secure-encrypt", "with --secure: payloads and metadata encrypted (AES-GCM; every participant alike)",
       &o->security.encrypt);
  flag("--check",
       "load and validate the configuration (files, scenario, options) and exit: 0 when valid, 2 with one line "
       "naming the file, key and reason; joins no DDS domain",
       &o->check_only);
}

std::string ArgParser::usage() const {
  std::ostringstream os;
  os << "usage: " << program_ << " [options]";
  for (const auto& p : pos_) os << (p.required ? " " : " [") << p.metavar << (p.required ? "" : "]");
  os << "\n\n" << description_ << "\n";
  if (!pos_.empty()) {
    os << "\narguments:\n";
    for (const auto& p : pos_) os << "  " << p.metavar << "\n      " << p.help << "\n";
  }
  os << "\noptions:\n  -h, --help\n      show this help and exit\n";
  for (const auto& o : opts_) {
    os << "  " << o.name << (o.metavar.empty() ? "" : " " + o.metavar) << "\n      " << o.help << "\n";
  }
  if (!epilog_.empty()) os << "\n" << epilog_;
  return os.str();
}

void ArgParser::parse(int argc, char** argv) {
  std::size_t next_pos = 0;
  auto fail = [&](const std::string& msg) {
    std::fprintf(stderr, "%s: error: %s\n(see %s --help)\n", program_.c_str(), msg.c_str(), program_.c_str());
    std::exit(2);
  };
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "-h" || a == "--help") {
      std::fputs(usage().c_str(), stdout);
      std::exit(0);
    }
    if (a.size() > 2 && a.rfind("--", 0) == 0) {
      std::string value;
      bool has_value = false;
      const auto eq = a.find('=');
      if (eq != std::string::npos) {
        value = a.substr(eq + 1);
        a = a.substr(0, eq);
        has_value = true;
      }
      const Opt* found = nullptr;
      for (const auto& o : opts_) {
        if (o.name == a) found = &o;
      }
      if (found == nullptr) fail("unknown option '" + a + "'");
      if (found->is_flag) {
        if (has_value) fail("option '" + a + "' takes no value");
        found->set("");
        continue;
      }
      if (!has_value) {
        if (i + 1 >= argc) fail("option '" + a + "' needs a value (" + found->metavar + ")");
        value = argv[++i];
      }
      const std::string why = found->set(value);
      if (!why.empty()) fail("invalid value '" + value + "' for " + a + " (" + found->metavar + "): " + why);
      continue;
    }
    if (next_pos >= pos_.size()) fail("unexpected argument '" + a + "'");
    *pos_[next_pos++].target = a;
  }
  for (std::size_t i = next_pos; i < pos_.size(); ++i) {
    if (pos_[i].required) fail("missing argument " + pos_[i].metavar);
  }
}

}  // namespace bilateral::dds
