// `uno run`'s model options and the config keys: a missing, damaged or
// mismatched model file, an unknown --experts value or too many learned
// experts exit 2 with a message; a good model file runs and can draw the
// expert plot.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "cli/run_command.hpp"
#include "support/constructed_model.hpp"
#include "support/in_process_cli.hpp"
#include "uno/odometry_config.hpp"

namespace uno::test {
namespace {

std::string write_file(const std::string& name, const std::vector<std::uint8_t>& bytes) {
  const std::string path = (std::filesystem::temp_directory_path() / name).string();
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  return path;
}

int run(std::vector<std::string> extra) {
  std::vector<std::string> args = {"run", "synthetic:car", "--max-frames", "3", "--quiet"};
  args.insert(args.end(), extra.begin(), extra.end());
  return run_cli(cli::run_command, args);
}

TEST(MoeCli, BadModelFilesAndOptionsExitTwo) {
  auto bytes = nn::test::ConstructedModel().bytes();
  const std::string good = write_file("uno_moe_good.unomodel", bytes);
  bytes[bytes.size() / 3] ^= 1;
  const std::string flipped = write_file("uno_moe_flipped.unomodel", bytes);
  bytes.resize(bytes.size() / 2);
  const std::string cut = write_file("uno_moe_cut.unomodel", bytes);
  EXPECT_EQ(run({"--model", "/nonexistent/x.unomodel"}), 2);
  EXPECT_EQ(run({"--model", flipped}), 2);
  EXPECT_EQ(run({"--model", cut}), 2);
  EXPECT_EQ(run({"--experts", "oracle"}), 2);
  EXPECT_EQ(run({"--experts", "learned"}), 2);  // no model
  EXPECT_EQ(run({"--model", good, "--learned-experts", "9"}), 2);
  EXPECT_EQ(run({"--model", good, "--learned-experts", "4"}), 2);  // the model has 3
  const std::string plot = (std::filesystem::temp_directory_path() / "uno_moe_plot.svg").string();
  EXPECT_EQ(run({"--model", good, "--learned-experts", "2", "--experts", "all", "--expert-plot", plot}), 0);
  EXPECT_TRUE(std::filesystem::exists(plot));
  for (const std::string& p : {good, flipped, cut, plot}) std::filesystem::remove(p);
}

TEST(MoeConfig, ExpertKeys) {
  OdometryConfig c;
  OdometryConfigValue v;
  v.type = OdometryConfigValue::Type::kText;
  v.text = "all";
  ASSERT_TRUE(set_odometry_config_key("experts", v, &c).ok());
  EXPECT_EQ(c.experts, ExpertMode::kAll);
  v.text = "some";
  EXPECT_FALSE(set_odometry_config_key("experts", v, &c).ok());
  OdometryConfigValue n;
  n.type = OdometryConfigValue::Type::kInteger;
  n.integer = 3;
  ASSERT_TRUE(set_odometry_config_key("learned_experts", n, &c).ok());
  EXPECT_EQ(c.learned_experts, 3);
  n.integer = 9;
  EXPECT_FALSE(set_odometry_config_key("learned_experts", n, &c).ok());
  EXPECT_STREQ(to_string(ExpertMode::kGeometric), "geometric");
}

}  // namespace
}  // namespace uno::test
