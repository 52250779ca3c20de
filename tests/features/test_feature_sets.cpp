// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <error_message.h>

#include <pcl_terrain/crf/spatial_model.h>
#include <pcl_terrain/features/image_cell_features.h>
#include <pcl_terrain/features/lidar_cell_features.h>

#include <gtest/gtest.h>

#include <string>

namespace {

using pcl_terrain::ImageFeatureParameters;
using pcl_terrain::ImageFeatureType;

TEST(FeatureSets, ImageSetNamesParseBackToTheirParameters)
{
  ImageFeatureParameters ltp;
  ltp.type = ImageFeatureType::ltp;
  ltp.ltp_threshold = 9;
  ImageFeatureParameters tsurf;
  tsurf.type = ImageFeatureType::tsurf;
  tsurf.tsurf_scale = 30.0f;
  tsurf.tsurf_gaussian = false;
  tsurf.tsurf_isolated = true;
  for (const auto& parameters : {ltp, tsurf}) {
    const std::string name = pcl_terrain::imageFeatureSetName(parameters);
    const ImageFeatureParameters parsed = pcl_terrain::imageFeatureSetParameters(name, "model.forest");
    EXPECT_EQ(parsed.type, parameters.type) << name;
    EXPECT_EQ(parsed.ltp_threshold, parameters.ltp_threshold) << name;
    EXPECT_EQ(parsed.tsurf_scale, parameters.tsurf_scale) << name;
    EXPECT_EQ(parsed.tsurf_gaussian, parameters.tsurf_gaussian) << name;
    EXPECT_EQ(parsed.tsurf_isolated, parameters.tsurf_isolated) << name;
  }
  EXPECT_EQ(pcl_terrain::imageFeatureSetName(tsurf), "tsurf sigma=30 flat isolated");
  EXPECT_EQ(pcl_terrain::featureSetKind("tsurf sigma=30 flat isolated"), "tsurf");
  EXPECT_EQ(pcl_terrain::featureSetKind(pcl_terrain::lidar_feature_set), "lidar");
}

TEST(FeatureSets, NonImageOrUnknownWordsAreRejectedNamingTheModel)
{
  using pcl_terrain_test::errorMessage;
  EXPECT_NE(errorMessage<pcl_terrain::InvalidInput>([] { pcl_terrain::imageFeatureSetParameters("lidar", "a.forest"); })
                .find("a.forest: a model of lidar features, not of camera features"),
            std::string::npos);
  EXPECT_NE(errorMessage<pcl_terrain::InvalidInput>([] { pcl_terrain::imageFeatureSetParameters("ltp k=9 wide", "b.forest"); })
                .find("b.forest: unknown word 'wide' in the feature set 'ltp k=9 wide'"),
            std::string::npos);
  for (const std::string set : {"ltp k=nine", "tsurf sigma=30px", "colour_texture_rectified mm=", "ltp k=1e99"})
    EXPECT_NE(errorMessage<pcl_terrain::InvalidInput>([&] { pcl_terrain::imageFeatureSetParameters(set, "c.forest"); })
                  .find("c.forest: no number in '" + set.substr(set.find(' ') + 1) + "' of the feature set '" + set + "'"),
              std::string::npos)
        << set;
}

TEST(FeatureSets, LidarAppearanceColumnsFollowTheFeatureNames)
{
  EXPECT_EQ(pcl_terrain::lidarFeatureColumn("h_max"), 0);
  EXPECT_EQ(pcl_terrain::lidarFeatureColumn("n_points"), pcl_terrain::lidar_feature_count - 1);
  EXPECT_EQ(pcl_terrain::lidarFeatureColumn("colour"), -1);
  const auto& columns = pcl_terrain::crf::lidar_appearance_columns;
  EXPECT_STREQ(pcl_terrain::lidar_feature_names[static_cast<std::size_t>(columns[0])], "i_mean");
  EXPECT_STREQ(pcl_terrain::lidar_feature_names[static_cast<std::size_t>(columns[1])], "i_median");
  EXPECT_STREQ(pcl_terrain::lidar_feature_names[static_cast<std::size_t>(columns[2])], "h_max");
}

} // namespace
