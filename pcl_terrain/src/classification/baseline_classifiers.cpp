// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/classification/baseline_classifiers.h>
#include <pcl_terrain/common/error.h>

#include <opencv2/ml.hpp>

#include <algorithm>

namespace pcl_terrain {

BaselineClassifier
baselineClassifier(const std::string& name)
{
  if (name == "mlp")
    return BaselineClassifier::mlp;
  if (name == "logistic")
    return BaselineClassifier::logistic;
  if (name == "svm")
    return BaselineClassifier::svm;
  if (name == "tree")
    return BaselineClassifier::tree;
  PCL_TERRAIN_THROW(InvalidParameter, "baseline classifier '" << name << "'; expected mlp, logistic, svm or tree");
}

namespace {

cv::Mat
standardized(const FeatureMatrix& values, const Eigen::RowVectorXf& mean, const Eigen::RowVectorXf& scale)
{
  cv::Mat out(static_cast<int>(values.rows()), static_cast<int>(values.cols()), CV_32F);
  for (Eigen::Index r = 0; r < values.rows(); ++r)
    for (Eigen::Index c = 0; c < values.cols(); ++c)
      out.at<float>(static_cast<int>(r), static_cast<int>(c)) = (values(r, c) - mean[c]) * scale[c];
  return out;
}

} // namespace

TrainPredict
baselineTrainPredict(BaselineClassifier kind)
{
  return [kind](const SampleSet& train, const FeatureMatrix& test) {
    if (train.size() == 0)
      PCL_TERRAIN_THROW(InvalidInput, "empty training set: no samples");
    const int classes = static_cast<int>(train.schema.class_names.size());
    const Eigen::RowVectorXf mean = train.values.colwise().mean();
    Eigen::RowVectorXf scale = ((train.values.rowwise() - mean).array().square().colwise().mean()).sqrt();
    for (Eigen::Index c = 0; c < scale.size(); ++c)
      scale[c] = scale[c] > 1e-12f ? 1.0f / scale[c] : 0.0f;
    const cv::Mat x = standardized(train.values, mean, scale);
    const cv::Mat x_test = standardized(test, mean, scale);
    cv::Mat labels(train.size(), 1, CV_32S);
    std::copy(train.labels.begin(), train.labels.end(), labels.ptr<int>(0));
    std::vector<int> predicted(static_cast<std::size_t>(test.rows()));
    cv::Mat out;
    switch (kind) {
    case BaselineClassifier::mlp: {
      auto mlp = cv::ml::ANN_MLP::create();
      mlp->setLayerSizes(std::vector<int>{x.cols, std::max(2, (x.cols + classes) / 2), classes});
      mlp->setActivationFunction(cv::ml::ANN_MLP::SIGMOID_SYM, 1.0, 1.0);
      mlp->setTrainMethod(cv::ml::ANN_MLP::RPROP);
      mlp->setTermCriteria(cv::TermCriteria(cv::TermCriteria::MAX_ITER + cv::TermCriteria::EPS, 500, 1e-6));
      cv::Mat targets = cv::Mat::zeros(x.rows, classes, CV_32F);
      for (int i = 0; i < x.rows; ++i)
        targets.at<float>(i, train.labels[static_cast<std::size_t>(i)]) = 1.0f;
      mlp->train(cv::ml::TrainData::create(x, cv::ml::ROW_SAMPLE, targets));
      mlp->predict(x_test, out);
      for (int i = 0; i < out.rows; ++i) {
        cv::Point best;
        cv::minMaxLoc(out.row(i), nullptr, nullptr, nullptr, &best);
        predicted[static_cast<std::size_t>(i)] = best.x;
      }
      return predicted;
    }
    case BaselineClassifier::logistic: {
      auto logistic = cv::ml::LogisticRegression::create();
      logistic->setLearningRate(0.01);
      logistic->setIterations(2000);
      logistic->setRegularization(cv::ml::LogisticRegression::REG_L2);
      logistic->setTrainMethod(cv::ml::LogisticRegression::MINI_BATCH);
      logistic->setMiniBatchSize(64);
      cv::Mat float_labels;
      labels.convertTo(float_labels, CV_32F);
      logistic->train(cv::ml::TrainData::create(x, cv::ml::ROW_SAMPLE, float_labels));
      logistic->predict(x_test, out);
      break;
    }
    case BaselineClassifier::svm: {
      auto svm = cv::ml::SVM::create();
      svm->setType(cv::ml::SVM::C_SVC);
      svm->setKernel(cv::ml::SVM::LINEAR);
      svm->setC(1.0);
      svm->setTermCriteria(cv::TermCriteria(cv::TermCriteria::MAX_ITER + cv::TermCriteria::EPS, 10000, 1e-4));
      svm->train(cv::ml::TrainData::create(x, cv::ml::ROW_SAMPLE, labels));
      svm->predict(x_test, out);
      break;
    }
    case BaselineClassifier::tree: {
      auto tree = cv::ml::DTrees::create();
      tree->setMaxDepth(25);
      tree->setMinSampleCount(2);
      tree->setCVFolds(0);
      tree->setUseSurrogates(false);
      tree->setMaxCategories(16);
      tree->setRegressionAccuracy(0.0f);
      tree->train(cv::ml::TrainData::create(x, cv::ml::ROW_SAMPLE, labels));
      tree->predict(x_test, out);
      break;
    }
    }
    cv::Mat as_int;
    out.convertTo(as_int, CV_32S);
    for (int i = 0; i < as_int.rows; ++i)
      predicted[static_cast<std::size_t>(i)] = std::clamp(as_int.at<int>(i, 0), 0, classes - 1);
    return predicted;
  };
}

} // namespace pcl_terrain
