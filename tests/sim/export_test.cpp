// SPDX-License-Identifier: Apache-2.0
// `navsim export`: file names and header lines are a contract with other tools.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace {

std::string first_line(const std::string& path) {
  std::ifstream f(path);
  std::string l;
  std::getline(f, l);
  return l;
}

std::size_t lines(const std::string& path) {
  std::ifstream f(path);
  std::size_t n = 0;
  for (std::string l; std::getline(f, l);) ++n;
  return n;
}

TEST(Export, CsvFilesAndHeaders) {
  const std::string dir = (std::filesystem::temp_directory_path() / ("navsim_export_test_" + std::to_string(getpid()))).string();
  std::filesystem::remove_all(dir);
  const std::string cmd = std::string(NAVSIM_EXE) + " export --trajectory traj02 --seed 3 --duration-s 60 --gnss-velocity on --out " + dir;
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  EXPECT_EQ(first_line(dir + "/truth.csv"), "t_s,lat_deg,lon_deg,h_m,vn_mps,ve_mps,vd_mps,roll_deg,pitch_deg,yaw_deg");
  EXPECT_EQ(first_line(dir + "/imu.csv"), "t_s,dtheta_x_rad,dtheta_y_rad,dtheta_z_rad,dvel_x_mps,dvel_y_mps,dvel_z_mps");
  EXPECT_EQ(first_line(dir + "/gnss.csv"), "t_s,lat_deg,lon_deg,h_m,sigma_n_m,sigma_e_m,sigma_d_m");
  EXPECT_EQ(first_line(dir + "/dvl.csv"), "t_s,vx_mps,vy_mps,vz_mps,valid");
  EXPECT_EQ(first_line(dir + "/depth.csv"), "t_s,depth_m");
  EXPECT_EQ(first_line(dir + "/gnss_velocity.csv"), "t_s,vn_mps,ve_mps,vd_mps,sigma_mps");
  EXPECT_EQ(lines(dir + "/imu.csv"), 6001u);    // 100 Hz over (0, 60] + header
  EXPECT_EQ(lines(dir + "/truth.csv"), 6002u);  // 0 .. 60 s inclusive + header
  EXPECT_EQ(lines(dir + "/gnss.csv"), 61u);
  EXPECT_EQ(lines(dir + "/dvl.csv"), 121u);
  EXPECT_EQ(lines(dir + "/depth.csv"), 61u);
  std::filesystem::remove_all(dir);
}

TEST(Export, UnknownScenarioKeyFailsWithMessage) {
  const std::string dir = (std::filesystem::temp_directory_path() / ("navsim_export_bad_" + std::to_string(getpid()))).string();
  std::filesystem::create_directories(dir);
  { std::ofstream(dir + "/bad.toml") << "[dvl]\nrat_hz = 3\n"; }
  const std::string cmd = std::string(NAVSIM_EXE) + " export --scenario " + dir + "/bad.toml --out " + dir + " 2> " + dir + "/err.txt";
  EXPECT_NE(std::system(cmd.c_str()), 0);
  EXPECT_EQ(first_line(dir + "/err.txt"), "navsim: " + dir + "/bad.toml: dvl.rat_hz: unknown key");
  std::filesystem::remove_all(dir);
}

}  // namespace
