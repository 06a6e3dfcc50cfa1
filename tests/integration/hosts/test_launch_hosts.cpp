// Issue 12 point 1: hosts in launch files. Bad host entries are refused before anything starts;
// --dry-run prints the exact command of each host; an ssh host (here a stand-in for ssh that runs
// the remote command on this machine) gets its files carried and its signals forwarded; netns hosts
// run in network namespaces that the launcher makes and deletes (also after SIGINT, and when a
// required service fails); a real flight across two namespaces. The namespace cases need root and
// iproute2 and are skipped without them (CI runs as root).
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <regex>
#include <sstream>

#include "support/process.hpp"

using curvetrack::test::bin;
using curvetrack::test::ChildProcess;
using namespace std::chrono_literals;

namespace {

const std::string kLauncher = std::string(CURVETRACK_SOURCE_DIR) + "/deploy/launch/curvetrack-launch";

struct LaunchDir {
  std::string dir = std::filesystem::canonical(curvetrack::test::make_temp_dir("launch-hosts")).string();
  ~LaunchDir() { std::filesystem::remove_all(dir); }
  std::string write(const std::string& name, const std::string& text, bool executable = false)
  {
    std::ofstream(dir + "/" + name) << text;
    if (executable) std::filesystem::permissions(dir + "/" + name, std::filesystem::perms::owner_all);
    return dir + "/" + name;
  }
};

std::unique_ptr<ChildProcess> launch(std::vector<std::string> args, std::map<std::string, std::string> env = {})
{
  args.insert(args.begin(), kLauncher);
  env.emplace("CURVETRACK_BIN_DIR", CURVETRACK_BIN_DIR);
  return std::make_unique<ChildProcess>(std::move(args), std::move(env));
}

// Running: a zombie (killed, its parent gone and not yet reaped by init) is not.
bool pid_alive(const std::string& pid_file)
{
  std::ifstream in(pid_file);
  pid_t pid = 0;
  if (!(in >> pid) || pid <= 0 || ::kill(pid, 0) != 0) return false;
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
  const auto paren = text.rfind(')');
  return paren == std::string::npos || text.compare(paren + 1, 3, " Z ") != 0;
}

bool netns_exists(const std::string& name) { return std::filesystem::exists("/run/netns/" + name); }

// "" if network namespaces can be made here, else why not.
std::string netns_unavailable()
{
  if (geteuid() != 0) return "needs root to create network namespaces";
  if (std::system("command -v ip >/dev/null 2>&1") != 0) return "needs iproute2 (ip)";
  const std::string probe = "ctprobe" + std::to_string(getpid());
  if (std::system(("ip netns add " + probe + " >/dev/null 2>&1").c_str()) != 0) return "ip netns add fails here";
  std::system(("ip netns del " + probe + " >/dev/null 2>&1").c_str());
  return "";
}

// Network namespace names of this test process: tests running in parallel never share one.
std::string ns_name(const std::string& what) { return "ct" + what + std::to_string(getpid()); }

}  // namespace

TEST(LaunchHosts, BadHostEntriesAreRefusedWithFileKeyAndLineAndNothingStarts)
{
  LaunchDir d;
  const std::string marker = d.dir + "/started";
  const std::string ns_a = ns_name("bada"), ns_b = ns_name("badb");
  // Line 1: hosts:, then the entries, then the services (the first, 3 lines, would leave the marker).
  const std::string good_hosts = "  a: {netns: " + ns_a + "}\n  b: {netns: " + ns_b + "}\n  g: {ssh: pilot@ground}\n";
  const std::string first =
      "  - name: first\n    executable: /bin/sh\n    args: [-c, 'touch " + marker + "; sleep 30']\n";
  const std::string link =
      "netns_setup:\n  links:\n    - {hosts: [a, b], interfaces: [ct0, ct0], addresses: [10.231.0.1/24, "
      "10.231.0.2/24]}\n";
  struct Case {
    std::string yaml;
    std::string expect;
  };
  const std::vector<Case> cases{
      {"hosts:\n" + good_hosts + "services:\n" + first + "  - {name: x, executable: /bin/true, host: nowhere}\n",
       ":9: services[1].host: no such host 'nowhere' (hosts: local, a, b, g)"},
      {"hosts:\n  g: [pilot@ground]\nservices:\n" + first, ":2: hosts.g: expected a map"},
      {"hosts:\n  g: {ssh: pilot@ground, netns: x}\nservices:\n" + first,
       ":2: hosts.g: expected exactly one of ssh, netns"},
      {"hosts:\n  g: {ssh: pilot@ground,\n      port: 22}\nservices:\n" + first,
       ":3: hosts.g.port: unknown key for an ssh host"},
      {"hosts:\n  g: {ssh: pilot@ground, workdir: opt/ct}\nservices:\n" + first,
       ":2: hosts.g.workdir: expected an absolute path"},
      {"hosts:\n  g: {ssh: 'pilot@ground station'}\nservices:\n" + first, ":2: hosts.g.ssh: expected [USER@]HOST"},
      {"hosts:\n  v: {netns: 'ct/bad'}\nservices:\n" + first, ":2: hosts.v.netns: not a network namespace name"},
      {"hosts:\n  local: {netns: ctx}\nservices:\n" + first, ":2: hosts.local: not a host name"},
      {"hosts:\n  a: {netns: ctx}\n  b: {netns: ctx}\nservices:\n" + first,
       ":3: hosts.b.netns: namespace ctx is also host a"},
      {"hosts:\n" + good_hosts + "services:\n" + first + "  - {name: x, executable: bin/tool, host: g}\n",
       ":9: services[1].executable: expected a name or an absolute path (host g runs it over ssh)"},
      {"hosts:\n" + good_hosts +
           "netns_setup:\n  links:\n    - {hosts: [a, g], interfaces: [ct0, ct0], addresses: [10.231.0.1/24, "
           "10.231.0.2/24]}\n"
           "services:\n" +
           first,
       ":7: netns_setup.links[0].hosts[1]: 'g' is not a netns host"},
      {"hosts:\n" + good_hosts +
           "netns_setup:\n  links:\n    - {hosts: [a, b], interfaces: [ct0, ct0], addresses: [10.231.0.300/24, "
           "10.231.0.2/24]}\n"
           "services:\n" +
           first,
       ":7: netns_setup.links[0].addresses[0]: expected an IPv4 address"},
      {"hosts:\n" + good_hosts +
           "netns_setup:\n  links:\n    - {hosts: [a, b], interfaces: [a-much-too-long-name, ct0], addresses: "
           "[10.231.0.1/24, "
           "10.231.0.2/24]}\nservices:\n" +
           first,
       ":7: netns_setup.links[0].interfaces[0]: not an interface name (at most 15"},
      {"hosts:\n" + good_hosts +
           "netns_setup:\n  links:\n    - {hosts: [a, b], interfaces: [ct0, ct0], addresses: [10.231.0.1/24, "
           "10.232.0.2/24]}\n"
           "services:\n" +
           first,
       ":7: netns_setup.links[0].addresses: expected two different addresses of one network"},
      {"hosts:\n" + good_hosts + link + "  colour: red\nservices:\n" + first, ":8: netns_setup.colour: unknown key"},
      // Valid hosts, but a service file is missing: refused before netns_setup makes anything.
      {"hosts:\n" + good_hosts + link + "services:\n" + first +
           "  - {name: x, executable: /bin/true, host: a, params_files: [missing.yaml]}\n",
       ":12: services[1].params_files[0]: no such file"},
      // A netns host whose namespace nobody made (as root: the namespace is missing; else: root is).
      {"hosts:\n  v: {netns: " + ns_name("missing") + "}\nservices:\n" + first +
           "  - {name: x, executable: /bin/true, host: v}\n",
       geteuid() == 0 ? ":2: hosts.v.netns: no network namespace " + ns_name("missing")
                      : "hosts: netns hosts need root"},
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const std::string file = d.write("bad" + std::to_string(i) + ".yaml", cases[i].yaml);
    auto p = launch({file});
    const auto rc = p->wait_for_exit(20s);
    ASSERT_TRUE(rc.has_value()) << p->describe();
    EXPECT_EQ(*rc, 2) << "case " << i << "\n" << p->describe();
    EXPECT_NE(p->errors().find("curvetrack-launch: error: " + file + cases[i].expect), std::string::npos)
        << "case " << i << ": " << p->errors();
    EXPECT_FALSE(std::filesystem::exists(marker)) << "case " << i << " started a service";
    EXPECT_FALSE(netns_exists(ns_a) || netns_exists(ns_b)) << "case " << i << " made a namespace";
  }
}

TEST(LaunchHosts, ANamespaceThatExistsIsNotTakenOverByNetnsSetup)
{
  if (const auto why = netns_unavailable(); !why.empty()) GTEST_SKIP() << why;
  LaunchDir d;
  const std::string mine = ns_name("own"), other = ns_name("new");
  ASSERT_EQ(std::system(("ip netns add " + mine).c_str()), 0);
  const std::string file =
      d.write("launch.yaml", "hosts:\n  a: {netns: " + mine + "}\n  b: {netns: " + other +
                                 "}\nnetns_setup: {}\nservices:\n  - {name: x, executable: /bin/true, host: a}\n");
  auto p = launch({file});
  const auto rc = p->wait_for_exit(20s);
  std::system(("ip netns del " + mine).c_str());
  ASSERT_EQ(rc, std::optional<int>(2)) << p->describe();
  EXPECT_NE(p->errors().find(file + ":2: hosts.a.netns: network namespace " + mine + " exists already"),
            std::string::npos)
      << p->errors();
  EXPECT_FALSE(netns_exists(other));
}

TEST(LaunchHosts, DryRunPrintsTheExactCommandOfEachHostAndStartsNothing)
{
  LaunchDir d;
  const std::string marker = d.dir + "/started";
  const std::string ns_a = ns_name("dra"), ns_b = ns_name("drb");
  d.write("p.yaml", "x:\n  ros__parameters: {}\n");
  d.write("profile.xml", "<dds/>\n");
  // Built piece by piece: the namespaces and the marker are this test's own.
  std::string text =
      "hosts:\n"
      "  ground: {ssh: pilot@ground-station, workdir: /opt/curvetrack, bin_dir: /opt/curvetrack/bin, "
      "ssh_options: [-p, \"2222\"]}\n";
  text += "  vehicle: {netns: " + ns_b + "}\n";
  text += "  relay: {netns: " + ns_a + "}\n";
  text +=
      "netns_setup:\n"
      "  links:\n"
      "    - {hosts: [relay, vehicle], interfaces: [ct0, ct1], addresses: [10.231.0.1/24, 10.231.0.2/24]}\n"
      "dds_profile: profile.xml\n"
      "services:\n"
      "  - {name: learner, host: ground, executable: curvetrack-learner, params_files: [p.yaml], "
      "environment: {MODE: a b}}\n";
  text += "  - {name: sim, host: vehicle, executable: /bin/touch, namespace: /uav1, params_files: [p.yaml], args: [" +
          marker + "]}\n";
  text += "  - {name: here, executable: /bin/touch, args: [" + marker + "]}\n";
  const std::string file = d.write("launch.yaml", text);
  auto p = launch({"--dry-run", file}, {{"ROS_DOMAIN_ID", "7"}});
  ASSERT_EQ(p->wait_for_exit(20s), std::optional<int>(0)) << p->describe();
  const std::string out = p->output();
  const std::string rel = d.dir.substr(1);  // the carried files keep their absolute paths under the stage folder
  const std::vector<std::string> expected{
      "netns_setup: ip netns add " + ns_b + "\n",
      "netns_setup: ip -n " + ns_b + " link set lo up\n",
      "netns_setup: ip netns add " + ns_a + "\n",
      "netns_setup: ip -n " + ns_a + " link add ct0 type veth peer name ct1 netns " + ns_b + "\n",
      "netns_setup: ip -n " + ns_a + " addr add 10.231.0.1/24 dev ct0\n",
      "netns_setup: ip -n " + ns_b + " addr add 10.231.0.2/24 dev ct1\n",
      "netns_setup: ip -n " + ns_b + " link set ct1 up\n",
      "netns_setup (on exit): ip netns del " + ns_a + "; ip netns del " + ns_b + "\n",
      "copy to ground: tar -C / -cf - " + rel + "/p.yaml " + rel +
          "/profile.xml | ssh -o BatchMode=yes -o ConnectTimeout=10 "
          "-p 2222 pilot@ground-station 'cd /opt/curvetrack && mkdir -p .curvetrack-launch/files && tar -xf - -C "
          ".curvetrack-launch/files'\n",
      std::string("learner@ground: ssh -o BatchMode=yes -o ConnectTimeout=10 -p 2222 pilot@ground-station ") +
          "'cd /opt/curvetrack || exit 127; exec sh -c ",
      // The domain of the launcher's environment goes with the service's own environment.
      " curvetrack-launch env '\"'\"'MODE=a b'\"'\"' ROS_DOMAIN_ID=7 /opt/curvetrack/bin/curvetrack-learner "
      "--params-file "
      ".curvetrack-launch/files" +
          d.dir + "/p.yaml --dds-profile .curvetrack-launch/files" + d.dir + "/profile.xml'\n",
      "sim@vehicle: ip netns exec " + ns_b + " /bin/touch --ns /uav1 --params-file " + d.dir +
          "/p.yaml --dds-profile " + d.dir + "/profile.xml " + marker + "\n",
      "here: /bin/touch --dds-profile " + d.dir + "/profile.xml " + marker + "\n",
  };
  for (const auto& e : expected) EXPECT_NE(out.find(e), std::string::npos) << "missing: " << e << "\nin:\n" << out;
  EXPECT_FALSE(std::filesystem::exists(marker));
  EXPECT_FALSE(netns_exists(ns_a) || netns_exists(ns_b));
}

// An ssh host, with a stand-in for ssh first in PATH that drops the options and the target and runs
// the remote command on this machine: the files are carried (tar through the session), the service
// runs in workdir with the carried copies and the launcher's domain, its lines are prefixed with
// the host, and SIGTERM reaches it through the session.
TEST(LaunchHosts, AnSshHostGetsItsFilesAndItsSignals)
{
  LaunchDir d;
  std::filesystem::create_directories(d.dir + "/fakebin");
  std::filesystem::create_directories(d.dir + "/remote");
  d.write("fakebin/ssh", "#!/bin/sh\nwhile [ $# -gt 1 ]; do shift; done\nexec sh -c \"$1\"\n", true);
  d.write("p.yaml", "show:\n  ros__parameters: {greeting: carried}\n");
  const std::string tool = d.write("show.sh",
                                   "#!/bin/sh\n"
                                   "trap 'echo stopped by TERM; exit 0' TERM\n"
                                   "echo \"in $(pwd) domain $ROS_DOMAIN_ID args $*\"\n"
                                   "echo \"content: $(cat \"$2\" | tail -1)\"\n"
                                   "echo up\n"
                                   "while :; do sleep 0.1; done\n",
                                   true);
  const std::string file =
      d.write("launch.yaml", "grace_period: 10\nhosts:\n  ground: {ssh: pilot@ground, workdir: " + d.dir +
                                 "/remote}\nservices:\n  - {name: show, host: ground, executable: " + tool +
                                 ", params_files: [p.yaml]}\n");
  const char* path = std::getenv("PATH");
  auto p = launch({file}, {{"PATH", d.dir + "/fakebin:" + (path ? path : "/usr/bin:/bin")}, {"ROS_DOMAIN_ID", "9"}});
  ASSERT_TRUE(p->wait_for_output("[show@ground] up", 20s)) << p->describe();
  const std::string copy = ".curvetrack-launch/files" + d.dir + "/p.yaml";
  EXPECT_TRUE(std::filesystem::exists(d.dir + "/remote/" + copy));
  EXPECT_NE(p->output().find("[show@ground] in " + d.dir + "/remote domain 9 args --params-file " + copy),
            std::string::npos)
      << p->output();
  EXPECT_NE(p->output().find("[show@ground] content:   ros__parameters: {greeting: carried}"), std::string::npos)
      << p->output();
  EXPECT_NE(p->output().find("[launch] copied 1 file(s) to host ground"), std::string::npos) << p->output();
  ::kill(p->pid(), SIGTERM);
  const auto rc = p->wait_for_exit(20s);
  ASSERT_TRUE(rc.has_value()) << p->describe();
  EXPECT_EQ(*rc, 128 + SIGTERM) << p->describe();
  EXPECT_NE(p->output().find("[show@ground] stopped by TERM"), std::string::npos) << p->describe();
  EXPECT_EQ(p->errors().find("did not stop"), std::string::npos) << p->errors();
}

// An executable that the ssh host does not have is bad input found there: exit 2 naming the service,
// the executable and the host, and nothing is started (the stand-in for ssh as above).
TEST(LaunchHosts, AnExecutableMissingOnAnSshHostIsRefusedWithExit2AndNothingStarts)
{
  LaunchDir d;
  std::filesystem::create_directories(d.dir + "/fakebin");
  std::filesystem::create_directories(d.dir + "/remote");
  d.write("fakebin/ssh", "#!/bin/sh\nwhile [ $# -gt 1 ]; do shift; done\nexec sh -c \"$1\"\n", true);
  const std::string marker = d.dir + "/started";
  const std::string file =
      d.write("launch.yaml", "hosts:\n  ground: {ssh: pilot@ground, workdir: " + d.dir +
                                 "/remote}\nservices:\n"
                                 "  - {name: present, host: ground, executable: /bin/sh, args: [-c, 'touch " +
                                 marker +
                                 "']}\n"
                                 "  - {name: learner, host: ground, executable: curvetrack-no-such-tool}\n"
                                 "  - {name: absent, host: ground, executable: " +
                                 d.dir + "/remote/no-such-file}\n");
  const char* path = std::getenv("PATH");
  auto p = launch({file}, {{"PATH", d.dir + "/fakebin:" + (path ? path : "/usr/bin:/bin")}});
  const auto rc = p->wait_for_exit(20s);
  ASSERT_TRUE(rc.has_value()) << p->describe();
  EXPECT_EQ(*rc, 2) << p->describe();
  EXPECT_NE(p->errors().find("service learner: executable 'curvetrack-no-such-tool' not found on host ground "
                             "(pilot@ground): not in the remote PATH"),
            std::string::npos)
      << p->errors();
  EXPECT_NE(p->errors().find("service absent: executable '" + d.dir + "/remote/no-such-file' not found on host ground"),
            std::string::npos)
      << p->errors();
  EXPECT_EQ(p->errors().find("service present:"), std::string::npos) << p->errors();
  EXPECT_FALSE(std::filesystem::exists(marker)) << "a service was started";
}

TEST(LaunchHosts, ARequiredServiceFailingInOneNamespaceStopsTheOtherAndEverythingIsRemoved)
{
  if (const auto why = netns_unavailable(); !why.empty()) GTEST_SKIP() << why;
  LaunchDir d;
  const std::string ns_a = ns_name("fa"), ns_b = ns_name("fb");
  const std::string pid_file = d.dir + "/sleeper.pid";
  const std::string file =
      d.write("launch.yaml",
              "grace_period: 2\n"
              "hosts:\n  ground: {netns: " +
                  ns_a + "}\n  vehicle: {netns: " + ns_b +
                  "}\n"
                  "netns_setup:\n  links:\n    - {hosts: [ground, vehicle], interfaces: [ct0, ct0], addresses: "
                  "[10.231.0.1/24, 10.231.0.2/24]}\n"
                  "services:\n"
                  "  - name: sleeper\n    host: vehicle\n    executable: /bin/sh\n    args: [-c, 'echo $$ > " +
                  pid_file +
                  "; exec sleep 60']\n"
                  "  - name: failer\n    host: ground\n    executable: /bin/sh\n"
                  "    args: [-c, 'ip -o addr show dev ct0; while [ ! -s " +
                  pid_file + " ]; do sleep 0.05; done; exit 3']\n");
  auto p = launch({file});
  const auto rc = p->wait_for_exit(30s);
  ASSERT_TRUE(rc.has_value()) << p->describe();
  EXPECT_EQ(*rc, 1) << p->describe();
  EXPECT_NE(p->output().find("[failer@ground] "), std::string::npos) << p->output();
  EXPECT_NE(p->output().find("inet 10.231.0.1/24"), std::string::npos) << p->output();  // in its own namespace
  EXPECT_NE(p->errors().find("required service failer@ground failed: stopping the rest"), std::string::npos)
      << p->errors();
  EXPECT_FALSE(pid_alive(pid_file));
  EXPECT_FALSE(netns_exists(ns_a) || netns_exists(ns_b));
  EXPECT_NE(p->output().find("[launch] netns_setup: deleted " + ns_b + ", " + ns_a), std::string::npos) << p->output();
}

TEST(LaunchHosts, SigintStopsEveryHostAndRemovesTheNamespaces)
{
  if (const auto why = netns_unavailable(); !why.empty()) GTEST_SKIP() << why;
  LaunchDir d;
  const std::string ns_a = ns_name("sa"), ns_b = ns_name("sb");
  const std::string file = d.write("launch.yaml",
                                   "grace_period: 2\n"
                                   "hosts:\n  ground: {netns: " +
                                       ns_a + "}\n  vehicle: {netns: " + ns_b +
                                       "}\n"
                                       "netns_setup:\n  links:\n    - {hosts: [ground, vehicle], interfaces: [ct0, "
                                       "ct0], addresses: [10.231.0.1/24, 10.231.0.2/24]}\n"
                                       "services:\n"
                                       "  - {name: one, host: ground, executable: /bin/sh, args: [-c, 'echo $$ > " +
                                       d.dir +
                                       "/one.pid; echo up; exec sleep 60']}\n"
                                       "  - {name: two, host: vehicle, executable: /bin/sh, args: [-c, 'echo $$ > " +
                                       d.dir +
                                       "/two.pid; echo up; exec sleep 60']}\n"
                                       "  - {name: three, executable: /bin/sh, args: [-c, 'echo $$ > " +
                                       d.dir + "/three.pid; echo up; exec sleep 60']}\n");
  auto p = launch({file});
  ASSERT_TRUE(p->wait_for_output("[one@ground] up", 20s)) << p->describe();
  ASSERT_TRUE(p->wait_for_output("[two@vehicle] up", 20s)) << p->describe();
  ASSERT_TRUE(p->wait_for_output("[three] up", 20s)) << p->describe();
  EXPECT_TRUE(netns_exists(ns_a) && netns_exists(ns_b));
  ::kill(p->pid(), SIGINT);  // the launcher only, as Ctrl-C in a terminal would reach it
  const auto rc = p->wait_for_exit(20s);
  ASSERT_TRUE(rc.has_value()) << p->describe();
  EXPECT_EQ(*rc, 128 + SIGINT) << p->describe();
  for (const char* s : {"one", "two", "three"}) EXPECT_FALSE(pid_alive(d.dir + "/" + s + ".pid")) << s;
  EXPECT_FALSE(netns_exists(ns_a) || netns_exists(ns_b));
}

TEST(LaunchHosts, AfterALauncherIsKilledTheNextLaunchDeletesWhatItLeftAndOnlyThat)
{
  if (const auto why = netns_unavailable(); !why.empty()) GTEST_SKIP() << why;
  LaunchDir d;
  const std::string ns_a = ns_name("ka"), ns_b = ns_name("kb");
  const std::string hosts = "hosts:\n  ground: {netns: " + ns_a + "}\n  vehicle: {netns: " + ns_b +
                            "}\n"
                            "netns_setup:\n  links:\n    - {hosts: [ground, vehicle], interfaces: [ct0, ct0], "
                            "addresses: [10.231.0.1/24, 10.231.0.2/24]}\n";
  const std::string first =
      d.write("first.yaml",
              hosts + "services:\n  - {name: sleeper, host: vehicle, executable: /bin/sh, args: [-c, 'echo $$ > " +
                  d.dir + "/sleeper.pid; echo up; exec sleep 60']}\n");
  auto killed = launch({first});
  ASSERT_TRUE(killed->wait_for_output("[sleeper@vehicle] up", 20s)) << killed->describe();
  const std::string launcher_pid = std::to_string(killed->pid());
  ::kill(killed->pid(), SIGKILL);  // no chance to clean up
  ASSERT_TRUE(killed->wait_for_exit(10s).has_value());
  ASSERT_TRUE(netns_exists(ns_a) && netns_exists(ns_b));
  ASSERT_TRUE(pid_alive(d.dir + "/sleeper.pid"));  // an orphan in the vehicle's namespace

  const std::string second =
      d.write("second.yaml",
              hosts + "services:\n  - {name: quick, host: ground, executable: /bin/sh, args: [-c, 'echo ran']}\n");
  auto dry = launch({"--dry-run", second});
  ASSERT_EQ(dry->wait_for_exit(20s), std::optional<int>(0)) << dry->describe();
  EXPECT_NE(dry->output().find("netns_setup (left by launcher pid " + launcher_pid), std::string::npos)
      << dry->output();
  EXPECT_TRUE(netns_exists(ns_a) && pid_alive(d.dir + "/sleeper.pid"));  // a dry run deletes nothing

  auto p = launch({second});
  ASSERT_EQ(p->wait_for_exit(30s), std::optional<int>(0)) << p->describe();
  const std::string left_by = ", left by launcher pid " + launcher_pid + " that is no longer running";
  for (const std::string& ns : {ns_a, ns_b}) {
    std::string deleted = "netns_setup: deleted ";
    deleted.append(ns).append(left_by);
    EXPECT_NE(p->errors().find(deleted), std::string::npos) << p->errors();
  }
  EXPECT_NE(p->output().find("[quick@ground] ran"), std::string::npos) << p->output();
  EXPECT_NE(p->errors().find("(stopped 1 process(es) still in it)"), std::string::npos) << p->errors();
  EXPECT_FALSE(pid_alive(d.dir + "/sleeper.pid")) << p->errors();
  EXPECT_FALSE(netns_exists(ns_a) || netns_exists(ns_b));
  EXPECT_FALSE(std::filesystem::exists("/run/curvetrack-launch/netns/" + ns_a));

  // A namespace of that name that no launcher made (no marker) is still not taken over.
  ASSERT_EQ(std::system(("ip netns add " + ns_a).c_str()), 0);
  auto refused = launch({second});
  const auto rc = refused->wait_for_exit(20s);
  std::system(("ip netns del " + ns_a).c_str());
  EXPECT_EQ(rc, std::optional<int>(2)) << refused->describe();
  EXPECT_NE(refused->errors().find("network namespace " + ns_a + " exists already"), std::string::npos)
      << refused->errors();
}

// A real flight across two simulated hosts: the mission planner on the ground, estimator,
// controller and sim on the vehicle, talking over the veth link with the UDP-only profile.
TEST(LaunchHosts, AFlightAcrossTwoNamespaces)
{
  if (const auto why = netns_unavailable(); !why.empty()) GTEST_SKIP() << why;
  for (const char* exe : {"curvetrack-planner", "curvetrack-estimator", "curvetrack-controller", "curvetrack-sim"})
    if (::access(bin(exe).c_str(), X_OK) != 0) GTEST_SKIP() << exe << " is not built";
  LaunchDir d;
  const std::string ns_a = ns_name("ga"), ns_b = ns_name("vb");
  const std::string params = "$(repo)/deploy/params/";
  const std::string file = d.write(
      "launch.yaml",
      "hosts:\n  ground: {netns: " + ns_a + "}\n  vehicle: {netns: " + ns_b +
          "}\n"
          "netns_setup:\n  links:\n    - {hosts: [ground, vehicle], interfaces: [ct0, ct0], addresses: [10.231.0.1/24, "
          "10.231.0.2/24]}\n"
          "dds_profile: $(repo)/deploy/profiles/udp.xml\n"
          "services:\n"
          "  - {name: planner, host: ground, executable: curvetrack-planner, namespace: /uav1, params_files: [" +
          params + "planner_hil.yaml, " + params +
          "airframe_hil.yaml]}\n"
          "  - {name: estimator, host: vehicle, executable: curvetrack-estimator, namespace: /uav1, params_files: [" +
          params +
          "estimator.yaml]}\n"
          "  - {name: controller, host: vehicle, executable: curvetrack-controller, namespace: /uav1, params_files: [" +
          params +
          "controller.yaml]}\n"
          "  - name: sim\n    host: vehicle\n    executable: curvetrack-sim\n    namespace: /uav1\n"
          "    params_files: [" +
          params + "sim_fixed_wing.yaml, " + params +
          "airframe_hil.yaml]\n"
          "    parameters: {duration: 3.0, initial_poses: [0.0, 0.0, 0.0, 15.0]}\n    exit_with: true\n");
  auto p = launch({file});
  const auto rc = p->wait_for_exit(90s);
  ASSERT_EQ(rc, std::optional<int>(0)) << p->describe();
  const std::regex summary(R"(\[launch\] summary \(sim@vehicle\): /uav1: 150 steps \(3\.0 s\), .*not crashed\n$)");
  EXPECT_TRUE(std::regex_search(p->output(), summary)) << p->output();
  EXPECT_FALSE(netns_exists(ns_a) || netns_exists(ns_b));
}
