// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <error_message.h>

#include <pcl_terrain/classification/evaluation.h>

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace {

using pcl_terrain::ConfusionMatrix;

TEST(Evaluation, RatesTableGivesEachMethodsRateAndPerClassRates)
{
  // Cell-wise: asphalt 3 of 4 right, grass 1 of 2 → rates 75 %, 50 %, mean 62.5 %.
  ConfusionMatrix cellwise(2), crf(2);
  cellwise.add({0, 0, 0, 0, 1, 1}, {0, 0, 0, 1, 1, 0});
  // CRF: all asphalt right, grass 1 of 2 → 100 %, 50 %, mean 75 %.
  crf.add({0, 0, 0, 0, 1, 1}, {0, 0, 0, 0, 1, 0});
  EXPECT_EQ(pcl_terrain::ratesMarkdown({{"cell-wise", &cellwise}, {"CRF", &crf}}, {"asphalt", "grass"}),
            "| method | classification rate (%) | asphalt (%) | grass (%) |\n"
            "|---|---:|---:|---:|\n"
            "| cell-wise | 62.5 | 75.0 | 50.0 |\n"
            "| CRF | 75.0 | 100.0 | 50.0 |\n");
}

TEST(Evaluation, ClassUnionIsSortedWithoutDuplicates)
{
  EXPECT_EQ(pcl_terrain::classUnion({"tiles", "asphalt"}, {"grass", "asphalt"}),
            (std::vector<std::string>{"asphalt", "grass", "tiles"}));
  EXPECT_EQ(pcl_terrain::classUnion({}, {"b", "a"}), (std::vector<std::string>{"a", "b"}));
}

TEST(Evaluation, RelabelSamplesMapsLabelsByName)
{
  pcl_terrain::SampleSet samples;
  samples.schema.class_names = {"grass", "asphalt"};
  samples.labels = {0, 1, 1, 0};
  pcl_terrain::relabelSamples(samples, {"asphalt", "gravel", "grass"});
  EXPECT_EQ(samples.labels, (std::vector<int>{2, 0, 0, 2}));
  EXPECT_EQ(samples.schema.class_names, (std::vector<std::string>{"asphalt", "gravel", "grass"}));
}

TEST(Evaluation, RelabelSamplesRejectsAMissingClass)
{
  pcl_terrain::SampleSet samples;
  samples.schema.class_names = {"grass", "tiles"};
  samples.labels = {0, 1};
  EXPECT_NE(pcl_terrain_test::errorMessage<pcl_terrain::InvalidParameter>(
                [&] { pcl_terrain::relabelSamples(samples, {"grass", "asphalt"}); })
                .find("class 'tiles' of the samples is not among the 2 new classes"),
            std::string::npos);
  EXPECT_EQ(samples.labels, (std::vector<int>{0, 1})); // unchanged
}

} // namespace
