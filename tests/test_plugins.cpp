// Plugin laws (docs/plugins.md) through the command line, with the test
// plugins of tests/plugins/: a plugin law is listed, read and validated like
// a built-in one, runs, and is recorded; every way of loading one that must
// fail does, with exit status 2, a message that says why, and nothing run.
// The out-of-tree example is tested by tests/plugin_example_test.sh.
#include <gtest/gtest.h>

#include "cli_support.h"
#include "controllers/sha256.h"

#include <filesystem>
#include <fstream>
#include <string>

namespace {
using namespace vppsim::test_support;  // runVppsim, scratchDir, readFile
namespace fs = std::filesystem;

const std::string kHoldTrunk = TEST_PLUGIN_HOLD_TRUNK;

// A TSLIP hop in place whose hip-torque law is `law_element`, with
// `plugins` (a <plugins> element or "") before the model.
fs::path writeScenario(const fs::path& dir, const std::string& law_element, const std::string& plugins = "") {
  const fs::path file = dir / "scenario.xml";
  std::ofstream(file) << "<scenario name=\"plugin-test\">\n"
                      << "  " << plugins << "\n"
                      << "  <model type=\"tslip\"/>\n"
                         "  <control>\n"
                         "    <leg_placement><vbla/></leg_placement>\n"
                      << "    <hip_torque>" << law_element << "</hip_torque>\n"
                      << "  </control>\n"
                         "  <initial><apex height=\"1.125\" trunk_angle=\"95deg\"/></initial>\n"
                         "  <simulate hops=\"3\"/>\n"
                         "</scenario>\n";
  return file;
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// FIPS 180-2 appendix B and the NIST examples: the empty message, "abc",
// the two-block message and a million a's.
TEST(Sha256, NistVectors) {
  EXPECT_EQ(vppsim::sha256Hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(vppsim::sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(vppsim::sha256Hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(vppsim::sha256Hex(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(Plugins, ListShowsThePluginLawWithItsParametersAndSaysWhatItLoaded) {
  const CommandResult r = runVppsim("list --plugin " + kHoldTrunk);
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "test.hold_trunk")) << r.output;
  EXPECT_TRUE(contains(r.output, "stiffness")) << r.output;
  EXPECT_TRUE(contains(r.output, "N m/rad")) << r.output;
  EXPECT_TRUE(contains(r.output, "loaded test-hold-trunk 1.0, laws test.hold_trunk (hip_torque)")) << r.output;
}

TEST(Plugins, RunsAndRecordsTheLibraryInTheSummary) {
  const fs::path dir = scratchDir("plugin-run");
  const fs::path file =
      writeScenario(dir, "<test.hold_trunk stiffness=\"2000\"/>", "<plugins><require name=\"test.hold_trunk\"/></plugins>");
  const CommandResult r =
      runVppsim("--plugin " + kHoldTrunk + " run " + file.string() + " --no-plots --quiet --out " + (dir / "out").string());
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string summary = readFile(dir / "out" / "summary.json");
  EXPECT_TRUE(contains(summary, "\"sha256\": \"" + vppsim::sha256OfFile(kHoldTrunk) + "\"")) << summary;
  EXPECT_TRUE(contains(summary, "\"path\": \"" + fs::canonical(kHoldTrunk).string() + "\"")) << summary;
  EXPECT_TRUE(contains(summary, "\"version\": \"1.0\"")) << summary;
}

TEST(Plugins, ParametersAreCheckedAsABuiltInLawsAreWithFileAndLine) {
  const fs::path dir = scratchDir("plugin-param");
  const fs::path file = writeScenario(dir, "<test.hold_trunk stiffness=\"-1\"/>");
  const CommandResult r = runVppsim("--plugin " + kHoldTrunk + " validate " + file.string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_TRUE(contains(r.output, "scenario.xml:6: <test.hold_trunk> stiffness: must be in [0, 100000] N m/rad, got -1")) << r.output;
}

TEST(Plugins, APluginOfAnotherApiVersionIsRefusedWithBothVersions) {
  const CommandResult r = runVppsim(std::string("list --plugin ") + TEST_PLUGIN_OTHER_API);
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_TRUE(contains(r.output, "was built for vppsim plugin API 2, and this vppsim has plugin API 1")) << r.output;
  EXPECT_TRUE(contains(r.output, "rebuild the plugin")) << r.output;
  EXPECT_FALSE(contains(r.output, "Control laws")) << "nothing may run: " << r.output;
}

TEST(Plugins, AMissingLibraryIsAnError) {
  const CommandResult r = runVppsim("list --plugin /nonexistent/liblab.so");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_TRUE(contains(r.output, "--plugin /nonexistent/liblab.so: no such library")) << r.output;
}

TEST(Plugins, ALibraryThatCannotBeLoadedPrintsDlerror) {
  const fs::path dir = scratchDir("plugin-not-elf");
  std::ofstream(dir / "fake.so") << "not a shared library\n";
  const CommandResult r = runVppsim("list --plugin " + (dir / "fake.so").string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_TRUE(contains(r.output, "cannot be loaded: ")) << r.output;
  EXPECT_TRUE(contains(r.output, "fake.so: invalid ELF header") || contains(r.output, "file too short"))
      << r.output;
}

TEST(Plugins, ALibraryWithoutTheEntryPointIsRefused) {
  const CommandResult r = runVppsim(std::string("list --plugin ") + TEST_PLUGIN_NO_ENTRY);
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_TRUE(contains(r.output, "has no entry point vppsim_plugin_register: not a vppsim plugin")) << r.output;
}

TEST(Plugins, ALawNameTwoLibrariesShareIsAClash) {
  const CommandResult r =
      runVppsim("list --plugin " + kHoldTrunk + std::string(" --plugin ") + TEST_PLUGIN_HOLD_TRUNK_AGAIN);
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_TRUE(contains(r.output, "law <test.hold_trunk>: clashes with the law of that name from " +
                                     fs::canonical(kHoldTrunk).string()))
      << r.output;
}

TEST(Plugins, ALawNameWithoutANamespaceIsRefused) {
  const CommandResult r = runVppsim(std::string("list --plugin ") + TEST_PLUGIN_UNNAMESPACED);
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_TRUE(contains(r.output, "a plugin law's name is namespaced")) << r.output;
}

TEST(Plugins, ARequireThatNoLoadedLibraryProvidesIsAnErrorBeforeAnythingRuns) {
  const fs::path dir = scratchDir("plugin-require");
  const fs::path file = writeScenario(dir, "<vppc/>", "<plugins><require name=\"lab.trunk_pd\"/></plugins>");
  const CommandResult r =
      runVppsim("--plugin " + kHoldTrunk + " run " + file.string() + " --no-plots --out " + (dir / "out").string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_TRUE(contains(r.output, "scenario.xml:2: <require> name: no loaded plugin provides the law \"lab.trunk_pd\""))
      << r.output;
  EXPECT_TRUE(contains(r.output, "loaded: " + fs::canonical(kHoldTrunk).string())) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(Plugins, AnUnknownDottedLawSaysHowToLoadAPlugin) {
  const fs::path dir = scratchDir("plugin-unknown");
  const fs::path file = writeScenario(dir, "<lab.trunk_pd/>");
  const CommandResult r = runVppsim("validate " + file.string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_TRUE(contains(r.output, "unknown law <lab.trunk_pd>")) << r.output;
  EXPECT_TRUE(contains(r.output, "with --plugin PATH")) << r.output;
}

// A scenario from someone else names laws, never libraries.
TEST(Plugins, AScenarioThatNamesALibraryIsRefused) {
  const fs::path dir = scratchDir("plugin-library-path");
  for (const std::string& plugins :
       {std::string("<plugins><require name=\"test.hold_trunk\" library=\"/tmp/evil.so\"/></plugins>"),
        std::string("<plugins><load path=\"/tmp/evil.so\"/></plugins>"),
        std::string("<plugins path=\"/tmp\"><require name=\"test.hold_trunk\"/></plugins>"),
        std::string("<plugins><require name=\"/tmp/evil.so\"/></plugins>")}) {
    const fs::path file = writeScenario(dir, "<test.hold_trunk/>", plugins);
    const CommandResult r = runVppsim("--plugin " + kHoldTrunk + " validate " + file.string());
    EXPECT_EQ(r.status, 2) << plugins << "\n" << r.output;
    EXPECT_TRUE(contains(r.output, "scenario.xml:2: ")) << r.output;
    EXPECT_TRUE(contains(r.output, "never a library")) << r.output;
  }
}

TEST(Plugins, ThePluginPathIsScannedAndWhatIsSkippedIsSaid) {
  const fs::path dir = scratchDir("plugin-path");
  fs::copy_file(kHoldTrunk, dir / "hold_trunk.so");
  fs::copy_file(TEST_PLUGIN_NO_ENTRY, dir / "no_entry.so");
  std::ofstream(dir / "README.txt") << "notes\n";
  const CommandResult r = runVppsim("list", "VPPSIM_PLUGIN_PATH=" + dir.string());
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "hold_trunk.so: loaded test-hold-trunk 1.0")) << r.output;
  EXPECT_TRUE(contains(r.output, "no_entry.so: skipped: has no entry point")) << r.output;
  EXPECT_TRUE(contains(r.output, "README.txt: skipped: not a plugin library")) << r.output;
  EXPECT_TRUE(contains(r.output, "test.hold_trunk")) << r.output;
}

}  // namespace
