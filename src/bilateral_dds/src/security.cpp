#include "bilateral_dds/security.hpp"

#include <openssl/bio.h>
#include <openssl/err.h>
#include <openssl/pem.h>
#include <openssl/pkcs7.h>
#include <openssl/x509.h>
#include <openssl/x509_vfy.h>

#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <memory>
#include <sstream>

namespace bilateral::dds {
namespace fs = std::filesystem;
namespace {

std::string env(const char* name) {
  const char* v = std::getenv(name);
  return v ? v : "";
}

std::string ssl_error() {
  const unsigned long e = ERR_get_error();
  if (e == 0) return "unknown OpenSSL error";
  char buf[256];
  ERR_error_string_n(e, buf, sizeof buf);
  return buf;
}

struct BioFree {
  void operator()(BIO* b) const { BIO_free_all(b); }
};
struct X509Free {
  void operator()(X509* x) const { X509_free(x); }
};
struct StoreFree {
  void operator()(X509_STORE* s) const { X509_STORE_free(s); }
};
struct Pkcs7Free {
  void operator()(PKCS7* p) const { PKCS7_free(p); }
};
struct KeyFree {
  void operator()(EVP_PKEY* k) const { EVP_PKEY_free(k); }
};
using Bio = std::unique_ptr<BIO, BioFree>;
using Cert = std::unique_ptr<X509, X509Free>;

Cert read_cert(const std::string& path, std::string& why) {
  Bio in(BIO_new_file(path.c_str(), "r"));
  if (!in) {
    why = path + ": cannot open";
    return nullptr;
  }
  Cert c(PEM_read_bio_X509(in.get(), nullptr, nullptr, nullptr));
  if (!c) why = path + ": not a PEM certificate (" + ssl_error() + ")";
  return c;
}

std::string subject_rfc2253(X509* c) {
  Bio out(BIO_new(BIO_s_mem()));
  X509_NAME_print_ex(out.get(), X509_get_subject_name(c), 0, XN_FLAG_RFC2253);
  char* data = nullptr;
  const long n = BIO_get_mem_data(out.get(), &data);
  return std::string(data, static_cast<std::size_t>(n));
}

std::unique_ptr<X509_STORE, StoreFree> store_of(X509* ca) {
  std::unique_ptr<X509_STORE, StoreFree> s(X509_STORE_new());
  X509_STORE_add_cert(s.get(), ca);
  return s;
}

// The content of an S/MIME document (openssl smime -sign -text) signed by a certificate the CA
// issued; "" with why set when the signature or the chain does not verify.
std::string signed_content(const std::string& path, X509* ca, std::string& why) {
  Bio in(BIO_new_file(path.c_str(), "r"));
  if (!in) {
    why = path + ": cannot open";
    return "";
  }
  BIO* content = nullptr;
  std::unique_ptr<PKCS7, Pkcs7Free> p7(SMIME_read_PKCS7(in.get(), &content));
  Bio content_owner(content);
  if (!p7) {
    why = path + ": not an S/MIME signed document (" + ssl_error() + ")";
    return "";
  }
  auto store = store_of(ca);
  Bio out(BIO_new(BIO_s_mem()));
  if (PKCS7_verify(p7.get(), nullptr, store.get(), content, out.get(), PKCS7_TEXT) != 1) {
    why = path + ": signature does not verify against the permissions CA (" + ssl_error() + ")";
    return "";
  }
  char* data = nullptr;
  const long n = BIO_get_mem_data(out.get(), &data);
  return std::string(data, static_cast<std::size_t>(n));
}

std::string element(const std::string& xml, const std::string& name) {
  const auto a = xml.find("<" + name + ">");
  const auto b = xml.find("</" + name + ">");
  if (a == std::string::npos || b == std::string::npos || b < a) return "";
  return xml.substr(a + name.size() + 2, b - a - name.size() - 2);
}

// The permissions' validity is local time ("2026-01-01T00:00:00"), as Fast DDS reads it.
bool parse_local(const std::string& text, std::time_t& out) {
  std::tm tm{};
  std::istringstream in(text);
  in >> std::get_time(&tm, "%Y-%m-%dT%H:%M:%S");
  if (in.fail()) return false;
  tm.tm_isdst = -1;
  out = std::mktime(&tm);
  return true;
}
}  // namespace

ResolvedSecurity resolve_security(const SecurityOptions& o, const std::string& participant_name) {
  ResolvedSecurity r;
  std::string keystore = o.keystore, enclave = o.enclave;
  if (keystore.empty() && env("ROS_SECURITY_ENABLE") == "true") keystore = env("ROS_SECURITY_KEYSTORE");
  if (keystore.empty()) return r;
  if (enclave.empty()) enclave = env("ROS_SECURITY_ENCLAVE_OVERRIDE");
  if (enclave.empty()) enclave = "/" + participant_name;
  if (enclave.front() != '/') enclave = "/" + enclave;
  r.enabled = true;
  r.permissive = env("ROS_SECURITY_STRATEGY") == "Permissive";
  r.enclave = enclave;
  r.dir = (fs::path(keystore) / "enclaves" / enclave.substr(1)).lexically_normal().string();
  r.encrypt = o.encrypt;
  return r;
}

std::string verify_enclave(const ResolvedSecurity& s) {
  const fs::path d(s.dir);
  if (!fs::is_directory(d)) return s.dir + ": no such enclave in the keystore (launch_scripts/keystore.sh add)";
  const std::string governance = s.encrypt ? "governance_encrypted.p7s" : "governance.p7s";
  for (const char* f : {"cert.pem", "key.pem", "identity_ca.cert.pem", "permissions_ca.cert.pem", "permissions.p7s"})
    if (!fs::is_regular_file(d / f)) return (d / f).string() + ": missing";
  if (!fs::is_regular_file(d / governance)) return (d / governance).string() + ": missing";
  std::string why;
  Cert identity_ca = read_cert((d / "identity_ca.cert.pem").string(), why);
  if (!identity_ca) return why;
  Cert permissions_ca = read_cert((d / "permissions_ca.cert.pem").string(), why);
  if (!permissions_ca) return why;
  Cert cert = read_cert((d / "cert.pem").string(), why);
  if (!cert) return why;
  {
    auto store = store_of(identity_ca.get());
    std::unique_ptr<X509_STORE_CTX, decltype(&X509_STORE_CTX_free)> ctx(X509_STORE_CTX_new(), &X509_STORE_CTX_free);
    X509_STORE_CTX_init(ctx.get(), store.get(), cert.get(), nullptr);
    if (X509_verify_cert(ctx.get()) != 1) {
      return (d / "cert.pem").string() + ": not valid under identity_ca.cert.pem (" +
             X509_verify_cert_error_string(X509_STORE_CTX_get_error(ctx.get())) + ")";
    }
  }
  {
    Bio in(BIO_new_file((d / "key.pem").string().c_str(), "r"));
    std::unique_ptr<EVP_PKEY, KeyFree> key(in ? PEM_read_bio_PrivateKey(in.get(), nullptr, nullptr, nullptr) : nullptr);
    if (!key) return (d / "key.pem").string() + ": not a readable PEM private key";
    if (X509_check_private_key(cert.get(), key.get()) != 1)
      return (d / "key.pem").string() + ": not the key of cert.pem";
  }
  if (signed_content((d / governance).string(), permissions_ca.get(), why).empty()) return why;
  const std::string permissions = signed_content((d / "permissions.p7s").string(), permissions_ca.get(), why);
  if (permissions.empty()) return why;
  const std::string subject = subject_rfc2253(cert.get());
  if (element(permissions, "subject_name") != subject) {
    return (d / "permissions.p7s").string() + ": granted to '" + element(permissions, "subject_name") +
           "', not to this certificate's subject '" + subject + "'";
  }
  std::time_t not_before = 0, not_after = 0;
  const std::time_t now = std::time(nullptr);
  if (!parse_local(element(permissions, "not_before"), not_before) ||
      !parse_local(element(permissions, "not_after"), not_after))
    return (d / "permissions.p7s").string() + ": no readable <validity>";
  if (now < not_before || now > not_after) {
    return (d / "permissions.p7s").string() + ": valid from " + element(permissions, "not_before") + " to " +
           element(permissions, "not_after") + " (local time), not now";
  }
  return "";
}

void apply_security(const ResolvedSecurity& s, eprosima::fastdds::dds::DomainParticipantQos& qos) {
  const fs::path d = fs::absolute(s.dir);
  auto uri = [&](const char* f) { return "file://" + (d / f).string(); };
  auto& p = qos.properties().properties();
  p.emplace_back("dds.sec.auth.plugin", "builtin.PKI-DH");
  p.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_ca", uri("identity_ca.cert.pem"));
  p.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_certificate", uri("cert.pem"));
  p.emplace_back("dds.sec.auth.builtin.PKI-DH.private_key", uri("key.pem"));
  p.emplace_back("dds.sec.access.plugin", "builtin.Access-Permissions");
  p.emplace_back("dds.sec.access.builtin.Access-Permissions.permissions_ca", uri("permissions_ca.cert.pem"));
  p.emplace_back("dds.sec.access.builtin.Access-Permissions.governance",
                 uri(s.encrypt ? "governance_encrypted.p7s" : "governance.p7s"));
  p.emplace_back("dds.sec.access.builtin.Access-Permissions.permissions", uri("permissions.p7s"));
  p.emplace_back("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
}

}  // namespace bilateral::dds
