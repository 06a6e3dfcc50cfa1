#include "dds/security.hpp"

#include <openssl/bio.h>
#include <openssl/err.h>
#include <openssl/pem.h>
#include <openssl/pkcs7.h>
#include <openssl/x509.h>
#include <openssl/x509_vfy.h>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

#include <filesystem>
#include <fstream>
#include <memory>

#include "core/input_error.hpp"

namespace curvetrack::dds {

namespace {

namespace fs = std::filesystem;

struct BioFree {
  void operator()(BIO* b) const { BIO_free_all(b); }
};
struct X509Free {
  void operator()(X509* x) const { X509_free(x); }
};
struct KeyFree {
  void operator()(EVP_PKEY* k) const { EVP_PKEY_free(k); }
};
struct StoreFree {
  void operator()(X509_STORE* s) const { X509_STORE_free(s); }
};
struct StoreCtxFree {
  void operator()(X509_STORE_CTX* c) const { X509_STORE_CTX_free(c); }
};
struct Pkcs7Free {
  void operator()(PKCS7* p) const { PKCS7_free(p); }
};
using BioPtr = std::unique_ptr<BIO, BioFree>;
using X509Ptr = std::unique_ptr<X509, X509Free>;
using KeyPtr = std::unique_ptr<EVP_PKEY, KeyFree>;
using StorePtr = std::unique_ptr<X509_STORE, StoreFree>;

const char* const kKey = "--security";

// OpenSSL's queued reasons, oldest first, and the queue emptied.
std::string openssl_errors()
{
  std::string out;
  while (const unsigned long code = ERR_get_error()) {
    char text[256];
    ERR_error_string_n(code, text, sizeof text);
    out += (out.empty() ? "" : "; ") + std::string(text);
  }
  return out.empty() ? std::string("no reason given") : out;
}

[[noreturn]] void bad(const std::string& file, const std::string& what)
{
  ERR_clear_error();
  throw InputError(file, kKey, 0, what);
}

std::string require_file(const fs::path& path, const std::string& what)
{
  std::error_code ec;
  if (!fs::is_regular_file(path, ec) || !std::ifstream(path).good())
    bad(path.string(), what + " not found or not readable");
  return path.string();
}

BioPtr open(const std::string& file)
{
  BioPtr bio(BIO_new_file(file.c_str(), "r"));
  if (!bio) bad(file, "cannot be opened: " + openssl_errors());
  return bio;
}

X509Ptr load_certificate(const std::string& file)
{
  BioPtr bio = open(file);
  X509Ptr cert(PEM_read_bio_X509(bio.get(), nullptr, nullptr, nullptr));
  if (!cert) bad(file, "not a PEM certificate: " + openssl_errors());
  return cert;
}

StorePtr store_of(const std::string& ca_file)
{
  X509Ptr ca = load_certificate(ca_file);
  StorePtr store(X509_STORE_new());
  if (!store || X509_STORE_add_cert(store.get(), ca.get()) != 1)
    bad(ca_file, "cannot be used as a CA: " + openssl_errors());
  return store;
}

void verify_certificate(X509* cert, const std::string& file, const std::string& ca_file)
{
  StorePtr store = store_of(ca_file);
  std::unique_ptr<X509_STORE_CTX, StoreCtxFree> ctx(X509_STORE_CTX_new());
  if (!ctx || X509_STORE_CTX_init(ctx.get(), store.get(), cert, nullptr) != 1)
    bad(file, "cannot be checked: " + openssl_errors());
  if (X509_verify_cert(ctx.get()) != 1)
    bad(file, std::string("is not a valid certificate of the identity CA ") + ca_file + ": " +
                  X509_verify_cert_error_string(X509_STORE_CTX_get_error(ctx.get())));
}

// No passphrase prompt: a protected key is an error, not a question on the terminal of a service.
int no_passphrase(char*, int, int, void*) { return 0; }

void verify_key(X509* cert, const std::string& key_file, const std::string& cert_file)
{
  BioPtr bio = open(key_file);
  KeyPtr key(PEM_read_bio_PrivateKey(bio.get(), nullptr, no_passphrase, nullptr));
  if (!key) bad(key_file, "not an unencrypted PEM private key: " + openssl_errors());
  if (X509_check_private_key(cert, key.get()) != 1) bad(key_file, "is not the private key of " + cert_file);
}

void verify_signed_document(const std::string& file, const std::string& ca_file)
{
  StorePtr store = store_of(ca_file);
  BioPtr bio = open(file);
  BIO* content = nullptr;  // the signed text of a clear-signed (multipart) document
  std::unique_ptr<PKCS7, Pkcs7Free> p7(SMIME_read_PKCS7(bio.get(), &content));
  BioPtr content_owner(content);
  if (!p7) bad(file, "not an S/MIME signed document: " + openssl_errors());
  BioPtr out(BIO_new(BIO_s_mem()));
  if (PKCS7_verify(p7.get(), nullptr, store.get(), content, out.get(), PKCS7_TEXT) != 1)
    bad(file, "its signature does not verify against the permissions CA " + ca_file +
                  " (changed after signing, or signed by another CA): " + openssl_errors());
}

}  // namespace

EnclaveFiles check_enclave(const std::string& keystore, const std::string& enclave)
{
  std::error_code ec;
  if (!fs::is_directory(keystore, ec))
    bad(keystore, "no keystore here (make one with deploy/security/make-keystore.sh)");
  if (enclave.empty() || enclave.front() != '/' || enclave.find("..") != std::string::npos)
    throw InputError("<command line>", "--enclave", 0,
                     "'" + enclave + "' is not an enclave name (an absolute name such as /uav1/controller)");
  const fs::path root(keystore);
  const fs::path dir = root / "enclaves" / enclave.substr(1);
  if (!fs::is_directory(dir, ec))
    bad(dir.string(), "the keystore has no enclave " + enclave +
                          " (one per service, named after its node: /uav1/controller; or give --enclave)");

  EnclaveFiles f;
  f.enclave = enclave;
  f.identity_ca = require_file(root / "public" / "identity_ca.cert.pem", "the identity CA's certificate");
  f.permissions_ca = require_file(root / "public" / "permissions_ca.cert.pem", "the permissions CA's certificate");
  f.governance = require_file(root / "public" / "governance.p7s", "the signed governance document");
  f.certificate = require_file(dir / "cert.pem", "the enclave's certificate");
  f.private_key = require_file(dir / "key.pem", "the enclave's private key");
  f.permissions = require_file(dir / "permissions.p7s", "the enclave's signed permissions document");

  X509Ptr cert = load_certificate(f.certificate);
  verify_certificate(cert.get(), f.certificate, f.identity_ca);
  verify_key(cert.get(), f.private_key, f.certificate);
  verify_signed_document(f.governance, f.permissions_ca);
  verify_signed_document(f.permissions, f.permissions_ca);
  return f;
}

void enable_security(eprosima::fastdds::dds::DomainParticipantQos& qos, const EnclaveFiles& files)
{
  auto& p = qos.properties().properties();
  const auto uri = [](const std::string& file) { return "file://" + fs::absolute(file).string(); };
  p.emplace_back("dds.sec.auth.plugin", "builtin.PKI-DH");
  p.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_ca", uri(files.identity_ca));
  p.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_certificate", uri(files.certificate));
  p.emplace_back("dds.sec.auth.builtin.PKI-DH.private_key", uri(files.private_key));
  p.emplace_back("dds.sec.access.plugin", "builtin.Access-Permissions");
  p.emplace_back("dds.sec.access.builtin.Access-Permissions.permissions_ca", uri(files.permissions_ca));
  p.emplace_back("dds.sec.access.builtin.Access-Permissions.governance", uri(files.governance));
  p.emplace_back("dds.sec.access.builtin.Access-Permissions.permissions", uri(files.permissions));
  p.emplace_back("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
}

}  // namespace curvetrack::dds
