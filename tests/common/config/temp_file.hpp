// Writes test params files into a per-process temporary folder.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

inline std::string write_temp_file(const std::string& name, const std::string& text)
{
  const auto dir = std::filesystem::path(testing::TempDir()) / ("curvetrack_config_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto path = dir / name;
  std::ofstream(path) << text;
  return path.string();
}
