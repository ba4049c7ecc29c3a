// The scenario reader against hostile files (issue 14, docs/hardening.md):
// a shared scenario must not carry a command into a gnuplot script or the
// terminal (names and free text by scenario/text_rules.h), nor bytes the JSON
// writer refuses (UTF-8), nor make the reader block, grow without bound or
// take quadratic time (FIFOs, devices, size, attribute and variant counts),
// nor echo a huge value in a message; sweep values obey the attribute's unit
// rules, and accuracies and steps finer than doubles can resolve are refused.
// The small inputs here are also fuzzer seeds, in fuzz/hostile/.
#include <gtest/gtest.h>

#include "reader_support.h"

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <string>

#include "scenario/scenario.h"
#include "bodies/units.h"

namespace vppsim {
namespace {
namespace fs = std::filesystem;
using test_support::errorOf;
using test_support::scenarioWith;

// message starts with prefix and contains every part.
void expectMessage(const std::string& message, const std::string& prefix,
                   std::initializer_list<const char*> parts = {}) {
  EXPECT_EQ(message.rfind(prefix, 0), 0u) << message;
  for (const char* p : parts) EXPECT_NE(message.find(p), std::string::npos) << message;
}

std::string errorOfFile(const std::string& path) {
  try {
    readScenarioFile(path);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

// A fresh folder for this test and process, removed at the end.
struct Scratch {
  explicit Scratch(const std::string& name)
      : path(fs::temp_directory_path() / ("vppsim-hostile-" + name + "-" + std::to_string(getpid()))) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~Scratch() { fs::remove_all(path); }
  fs::path path;
};

TEST(ScenarioReaderHostile, NameWithANewlineWouldEndAGnuplotCommand) {
  const std::string name = "x&#10;system(&quot;touch /tmp/owned&quot;)&#10;print 1&#10;";
  expectMessage(errorOf("<scenario name=\"" + name + "\"/>"),
                "t.xml:1: <scenario> name: control character at byte 2; a name is one line");
  expectMessage(errorOf("<scenario name=\"\"/>"),
                "t.xml:1: <scenario> name: got \"\", allowed: any non-empty text");
  expectMessage(errorOf("<scenario name=\"" + std::string(101, 'n') + "\"/>"),
                "t.xml:1: <scenario> name: 101 bytes long; at most 100");
  // The same through --set, and through a variant's <set>.
  expectMessage(errorOf(scenarioWith({}), {"@name=a\nb"}), "--set @name=a\\x0Ab: <scenario> name: control");
  expectMessage(errorOf(scenarioWith({"<compare><variant name=\"v\">",
                                      "<set path=\"@name\" value=\"a&#9;b\"/></variant></compare>"})),
                "t.xml:3: <set path=\"@name\" value=\"a\\x09b\">: <scenario> name: control character");
  expectMessage(errorOf(scenarioWith({"<compare><variant name=\"a&#27;[2J\"/></compare>"})),
                "t.xml:2: <variant> name: control character at byte 2");
}

TEST(ScenarioReaderHostile, DescriptionIsFreeTextOfBoundedLength) {
  EXPECT_EQ(readScenarioText(scenarioWith({"<description>two\n\tlines</description>"}), "t.xml").description,
            "two\n\tlines");
  expectMessage(errorOf(scenarioWith({"<description>bell&#7;</description>"})),
                "t.xml:2: <description> text: control character at byte 5; only newlines and tabs");
  expectMessage(errorOf(scenarioWith({"<description>" + std::string(4001, 'd') + "</description>"})),
                "t.xml:2: <description> text: 4001 bytes long; at most 4000");
}

TEST(ScenarioReaderHostile, BytesThatAreNotUtf8NameTheirLine) {
  expectMessage(
      errorOf(scenarioWith({"<description>ok</description>", "<description>caf\xE9</description>"})),
      "t.xml:3: not valid UTF-8 (a scenario is UTF-8 text): \"<description>caf\\xE9</description>\"");
  expectMessage(errorOf("<scenario name=\"\xC3\x28\"/>"), "t.xml:1: not valid UTF-8");
  expectMessage(errorOf(scenarioWith({}), {"@name=caf\xE9"}),
                "--set @name=caf\\xE9: the value is not valid UTF-8");
  // A character reference that makes an invalid sequence is caught by the
  // name rule (and would be a malformed number anywhere else).
  expectMessage(errorOf("<scenario name=\"a&#xD800;\"/>"), "t.xml:1: <scenario> name: not valid UTF-8");
}

TEST(ScenarioReaderHostile, NothingOfTheFileIsSilentlyIgnored) {
  // tinyxml2 stops at a NUL byte: the rest of the file would be dropped.
  expectMessage(errorOf(std::string("<scenario name=\"a\"/>\0<junk/>", 28)),
                "t.xml:1: a NUL byte (a scenario is UTF-8 text)");
  // Text outside the root element is kept by the parser, never read.
  expectMessage(errorOf("--set control/leg_placement/vbla@mu=0.3\n<scenario name=\"a\"/>"),
                "t.xml:1: text \"--set control/leg_placement/vbla@mu=0.3\\x0A\" outside <scenario>");
  // After it, the parser itself refuses text.
  expectMessage(errorOf("<scenario name=\"a\"/>\ntrailing words"), "t.xml:2: XML syntax error");
}

TEST(ScenarioReaderHostile, NumbersADoubleCannotHoldAreRefusedNotRounded) {
  // strtod reads 1e-400 as 0 and 1e400 as infinity: a silently other value.
  const std::string vppc = scenarioWith({"<control><hip_torque><vppc/></hip_torque></control>"});
  expectMessage(errorOf(scenarioWith({}), {"model/trunk@mass=1e-400"}),
                "--set model/trunk@mass=1e-400: <trunk> mass: got \"1e-400\": too small for a double: it "
                "would be read as 0");
  expectMessage(
      errorOf(vppc, {"control/hip_torque/vppc@gamma=-1e-400deg"}),
      "--set control/hip_torque/vppc@gamma=-1e-400deg: <vppc> gamma: got \"-1e-400deg\": too small");
  expectMessage(errorOf(scenarioWith({}), {"model/trunk@mass=1e400"}),
                "--set model/trunk@mass=1e400: <trunk> mass: got \"1e400\": too large for a double");
  expectMessage(errorOf(scenarioWith({}), {"model/trunk@mass=2e-308"}), "--set model/trunk@mass=2e-308",
                {"a denormal"});
  EXPECT_EQ(errorOf(vppc, {"control/hip_torque/vppc@gamma=0"}), "");
  EXPECT_EQ(errorOf(scenarioWith({}), {"model/trunk@mass=2.3e-308"}), "");
}

TEST(ScenarioReaderHostile, OnlyARegularFileOfBoundedSizeIsRead) {
  const Scratch scratch("files");
  const std::string fifo = (scratch.path / "fifo.xml").string();
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  // Blocked forever before: a FIFO without a writer.
  expectMessage(errorOfFile(fifo), fifo + ": cannot read: not a regular file");
  expectMessage(errorOfFile("/dev/zero"), "/dev/zero: cannot read: not a regular file");
  expectMessage(errorOfFile(scratch.path.string()),
                scratch.path.string() + ": cannot read: not a regular file");
  // A sparse file: its size alone is refused, nothing is read.
  const fs::path big = scratch.path / "big.xml";
  std::ofstream(big) << "<scenario name=\"s\"/>";
  fs::resize_file(big, kMaxScenarioBytes + 1);
  expectMessage(errorOfFile(big.string()), big.string() + ": cannot read: more than 16777216 bytes (16 MiB)");
  // At the limit it is read (and its padding refused as such, not ignored).
  fs::resize_file(big, kMaxScenarioBytes);
  expectMessage(errorOfFile(big.string()), big.string() + ":1: a NUL byte");
  const std::string control =
      std::string("<scenario name=\"s\">") + test_support::kRequiredControl + "</scenario>";
  std::ofstream(big, std::ios::trunc) << control << std::string(kMaxScenarioBytes - control.size(), ' ');
  ASSERT_EQ(fs::file_size(big), kMaxScenarioBytes);
  EXPECT_EQ(errorOfFile(big.string()), "");
}

TEST(ScenarioReaderHostile, MessagesQuoteAtMost80BytesOfAValue) {
  const std::string huge(1 << 20, '7');
  for (const std::string& xml :
       {scenarioWith({"<control><leg_placement><vbla mu=\"" + huge + "\"/></leg_placement></control>"}),
        scenarioWith({"<simulate integrator=\"" + huge + "\"/>"}),
        scenarioWith({"<model>" + huge + "</model>"}), scenarioWith({"<model a" + huge + "=\"1\"/>"}),
        scenarioWith({"<m" + huge + "/>"}), "<s" + huge + "/>"}) {
    const std::string message = errorOf(xml);
    EXPECT_FALSE(message.empty());
    EXPECT_LT(message.size(), 600u) << message.substr(0, 600);
    EXPECT_NE(message.find(" bytes)"), std::string::npos) << message.substr(0, 600);
  }
  expectMessage(errorOf(scenarioWith({}), {"@x=" + huge}), "--set @x=777", {"... ("});
}

TEST(ScenarioReaderHostile, AnElementWithTooManyAttributesIsRefusedBeforeParsing) {
  std::string many;
  for (int i = 0; i < 65; ++i) many += " a" + std::to_string(i) + "=\"1\"";
  expectMessage(errorOf(scenarioWith({"<!-- a=1 -->", "<model" + many + "/>"})),
                "t.xml:3: <model> has 65 attributes; an element may have at most 64");
  // Equals signs in values, comments and CDATA are not attributes.
  const std::string equals(200, '=');
  EXPECT_EQ(
      readScenarioText(scenarioWith({"<!-- " + equals + " -->",
                                     "<description><![CDATA[" + equals + "]]>" + equals + "</description>",
                                     "<compare><variant name=\"" + equals.substr(0, 100) + "\"/></compare>"}),
                       "t.xml")
          .variants.size(),
      1u);
}

TEST(ScenarioReaderHostile, VariantsAreCappedAndKeepNoDescription) {
  std::string variants;
  for (std::size_t i = 0; i <= kMaxVariants; ++i)
    variants += "<variant name=\"v" + std::to_string(i) + "\"/>";
  expectMessage(errorOf(scenarioWith({"<compare>", variants, "</compare>"})),
                "t.xml:3: <compare> has more than 1000 <variant>s");
  const Scenario s = readScenarioText(
      scenarioWith({"<description>base</description>", "<compare><variant name=\"a\"/></compare>"}), "t.xml");
  EXPECT_EQ(s.description, "base");
  EXPECT_EQ(s.variants.at(0).scenario.description, "");
}

TEST(ScenarioReaderHostile, SweepValuesFollowTheAttributesUnitRules) {
  // Swept 0.1745 and 0.349 kg before; --set refuses the same value.
  const std::string mass = "<parameter path=\"model/trunk@mass\" ";
  const std::string refused = "\"deg\" is allowed only on angles and angular rates";
  expectMessage(
      errorOf(scenarioWith({"<sweep metrics=\"hops\">", mass + "values=\"10deg 20deg\"/>", "</sweep>"})),
      "t.xml:3: <parameter path=\"model/trunk@mass\"> value 10deg: <trunk> mass: got \"10deg\"",
      {refused.c_str()});
  expectMessage(
      errorOf(scenarioWith({"<sweep metrics=\"hops\">", mass + "values=\"80 20deg\"/>", "</sweep>"})),
      "t.xml:3: <parameter path=\"model/trunk@mass\"> value 20deg: <trunk> mass", {refused.c_str()});
  expectMessage(errorOf(scenarioWith({"<sweep metrics=\"hops\">",
                                      mass + "from=\"10deg\" to=\"20deg\" steps=\"3\"/>", "</sweep>"})),
                "t.xml:3: <parameter path=\"model/trunk@mass\"> value 10deg: <trunk> mass",
                {refused.c_str()});
  expectMessage(errorOf(scenarioWith({"<sweep metrics=\"hops\">",
                                      mass + "from=\"70\" to=\"20deg\" steps=\"3\"/>", "</sweep>"})),
                "t.xml:3: <parameter> to: written in another unit than from");
  expectMessage(
      errorOf(scenarioWith({"<sweep metrics=\"hops\">",
                            "<parameter path=\"initial/apex@trunk_rate\" values=\"10deg\"/>", "</sweep>"})),
      "t.xml:3: <parameter path=\"initial/apex@trunk_rate\"> value 10deg: <apex> trunk_rate: got "
      "\"10deg\"; an angular rate is written with suffix rad/s or deg/s");
  // Angles in degrees, from/to included, give the same SI values as before.
  const Scenario s = readScenarioText(
      scenarioWith(
          {"<sweep metrics=\"hops\">",
           "<parameter path=\"control/hip_torque/vppc@gamma\" from=\"-10deg\" to=\"10deg\" steps=\"3\"/>",
           "</sweep>", "<control><hip_torque><vppc/></hip_torque></control>"}),
      "t.xml");
  ASSERT_EQ(s.sweep.points.size(), 3u);
  for (const SweepGridPoint& p : s.sweep.points)
    EXPECT_EQ(p.scenario.control.at(Slot::HipTorque).params.at("gamma"), p.values[0]);
  EXPECT_EQ(s.sweep.points[0].values[0], -10 * kPi / 180.0);
}

TEST(ScenarioReaderHostile, AccuraciesAndStepsFinerThanDoublesResolveAreRefused) {
  const std::string robust = "<analysis><stability/><robustness/></analysis>";
  // Never ended before (one hop, the event bracket below the spacing of t).
  expectMessage(errorOf(scenarioWith({}), {"simulate@accuracy=1e-13"}),
                "--set simulate@accuracy=1e-13: <simulate> accuracy: must be in [1e-12, 0.01], got 1e-13");
  expectMessage(errorOf(scenarioWith({}), {"analysis@accuracy=1e-14"}),
                "--set analysis@accuracy=1e-14: <analysis> accuracy: must be in [1e-12, 0.0001]");
  expectMessage(errorOf(scenarioWith({robust}), {"analysis/robustness@accuracy=1e-13"}),
                "--set analysis/robustness@accuracy=1e-13: <robustness> accuracy: must be in [1e-12");
  // A non-finite Jacobian before.
  expectMessage(
      errorOf(scenarioWith({robust}), {"analysis/stability@steps=1e-20 1e-4 1e-4 1e-4"}),
      "--set analysis/stability@steps=1e-20 1e-4 1e-4 1e-4: <stability> steps: each element must be in "
      "[1e-10, 1]");
  // A bisection that could never shrink its interval, a scan of 1e302 probes.
  expectMessage(
      errorOf(scenarioWith({robust}), {"analysis/robustness@vx_tolerance=1e-300"}),
      "--set analysis/robustness@vx_tolerance=1e-300: <robustness> vx_tolerance: must be in [1e-06, 100]");
  expectMessage(errorOf(scenarioWith({robust}), {"analysis/robustness@vx_step=1e-300"}),
                "--set analysis/robustness@vx_step=1e-300: <robustness> vx_step: must be in [0.001, 100]");
  EXPECT_EQ(errorOf(scenarioWith({robust}), {"simulate@accuracy=1e-12", "analysis@accuracy=1e-12"}), "");
}

}  // namespace
}  // namespace vppsim
