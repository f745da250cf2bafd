// The scan cache: a second load reads what the first computed; any change makes a new entry;
// a damaged or unwritable cache costs time, never correctness.
#include "glissade/scan/scan_cache.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "cgal_data.h"

namespace glissade {
namespace {

std::string freshDirectory(const std::string& name) {
  const std::string dir = ::testing::TempDir() + "/scan_cache_" + name + "_" + std::to_string(::getpid());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// A small real mesh (meshes decompose the same way every run; see reconstructSurface for clouds).
ScanRecipe cactus() {
  ScanRecipe recipe;
  recipe.input = testing::cgalDataFile("data/meshes/cactus.off");
  recipe.decomposition.max_parts = 8;
  return recipe;
}

void expectSameParts(const std::vector<ConvexPart>& a, const std::vector<ConvexPart>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].margin, b[i].margin);
    EXPECT_EQ(a[i].points, b[i].points);
  }
}

TEST(ScanCacheTest, TheSecondLoadReadsWhatTheFirstComputed) {
  const std::string dir = freshDirectory("second");
  const ScanRecipe recipe = cactus();
  const CachedScan first = cachedScan(recipe, dir);
  EXPECT_FALSE(first.report.from_cache);
  EXPECT_EQ(first.key.size(), 32u);
  EXPECT_TRUE(std::filesystem::exists(dir + "/" + first.key + ".parts"));
  EXPECT_TRUE(std::filesystem::exists(first.cleaned_mesh));
  const CachedScan second = cachedScan(recipe, dir);
  EXPECT_TRUE(second.report.from_cache);
  EXPECT_EQ(second.key, first.key);
  expectSameParts(second.parts, first.parts);
  EXPECT_EQ(second.report.cleaned_points, first.report.cleaned_points);
  EXPECT_EQ(second.report.decomposition.parts, first.report.decomposition.parts);
  // the pipeline run again gives the same parts: the cache stores the computation, not a variant
  expectSameParts(runScanPipeline(recipe).parts, first.parts);
}

TEST(ScanCacheTest, AnyChangeToTheRecipeOrTheFileMakesANewKey) {
  ScanRecipe recipe = cactus();
  const std::string key = scanCacheKey(recipe);
  EXPECT_EQ(scanCacheKey(recipe), key);
  ScanRecipe other = recipe;
  other.decomposition.max_parts = 9;
  EXPECT_NE(scanCacheKey(other), key);
  other = recipe;
  other.p_B.z() += 1e-9;
  EXPECT_NE(scanCacheKey(other), key);
  other = recipe;
  other.outliers.neighbours = 0;
  EXPECT_NE(scanCacheKey(other), key);
  // the same recipe on a file with one more byte
  const std::string copy = freshDirectory("bytes") + "/cactus.off";
  std::filesystem::copy_file(recipe.input, copy);
  other = recipe;
  other.input = copy;
  EXPECT_EQ(scanCacheKey(other), key);  // the file's bytes count, not its name
  std::ofstream(copy, std::ios::app) << ' ';
  EXPECT_NE(scanCacheKey(other), key);
}

TEST(ScanCacheTest, ADamagedEntryIsComputedAgain) {
  const std::string dir = freshDirectory("damaged");
  const ScanRecipe recipe = cactus();
  const CachedScan first = cachedScan(recipe, dir);
  const std::string entry = dir + "/" + first.key + ".parts";
  std::filesystem::resize_file(entry, std::filesystem::file_size(entry) / 2);
  const CachedScan again = cachedScan(recipe, dir);
  EXPECT_FALSE(again.report.from_cache);
  expectSameParts(again.parts, first.parts);
  EXPECT_TRUE(cachedScan(recipe, dir).report.from_cache);  // and mended
}

TEST(ScanCacheTest, AnUnwritableCacheStillGivesTheScan) {
  const ScanRecipe recipe = cactus();
  const CachedScan scan = cachedScan(recipe, "/proc/glissade-cannot-be-here");
  EXPECT_FALSE(scan.report.from_cache);
  EXPECT_FALSE(scan.parts.empty());
  EXPECT_TRUE(scan.cleaned_mesh.empty());
}

TEST(ScanCacheTest, TheDefaultDirectoryFollowsTheEnvironment) {
  ::setenv("GLISSADE_CACHE_DIR", "/tmp/glissade-cache-test", 1);
  EXPECT_EQ(defaultScanCacheDirectory(), "/tmp/glissade-cache-test");
  ::unsetenv("GLISSADE_CACHE_DIR");
  ::setenv("XDG_CACHE_HOME", "/tmp/xdg", 1);
  EXPECT_EQ(defaultScanCacheDirectory(), "/tmp/xdg/glissade");
  ::unsetenv("XDG_CACHE_HOME");
  ::setenv("HOME", "/home/someone", 1);
  EXPECT_EQ(defaultScanCacheDirectory(), "/home/someone/.cache/glissade");
}

}  // namespace
}  // namespace glissade
