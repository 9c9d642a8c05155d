#pragma once
// Dataset: the cases a learner sees, as an Eigen matrix (one row per case, one column per attribute).
//
// Discrete attributes hold the index of their value (0, 1, ... into Attribute::values); continuous
// ones hold the number itself. A missing value is NaN. Each case has a class index and a weight
// (1 unless merged or boosted). compact() merges identical cases of the same class into one case
// whose weight is their sum: every learner here treats weight w exactly like w identical copies, so
// compacting changes no result, only the time it takes (a 1 Hz sensor log repeats itself a lot).

#include <Eigen/Core>
#include <QString>
#include <QStringList>
#include <cmath>
#include <limits>
#include <vector>

namespace ts::learn {

struct Attribute
{
    enum class Type { Discrete, Continuous };
    QString name;
    Type type = Type::Discrete;
    QStringList values; ///< discrete only: the words of its values ("Off", "On")

    bool isDiscrete() const { return type == Type::Discrete; }
    static Attribute discrete(QString name, QStringList values);
    static Attribute continuous(QString name);
};

/// Cases one per row, contiguous: what classifiers read a case from.
using RowMatrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// The same values one case per row (faster than Eigen's own conversion for tall matrices).
RowMatrix toRows(const Eigen::MatrixXf& x);

constexpr float kMissing = std::numeric_limits<float>::quiet_NaN();
inline bool isMissing(float v)
{
    return std::isnan(v);
}

class Dataset
{
public:
    Dataset() = default;
    Dataset(std::vector<Attribute> attributes, QStringList classes);

    const std::vector<Attribute>& attributes() const { return m_attributes; }
    const QStringList& classes() const { return m_classes; }
    int attributeCount() const { return static_cast<int>(m_attributes.size()); }
    int classCount() const { return static_cast<int>(m_classes.size()); }
    int size() const { return static_cast<int>(m_y.size()); }

    /// Room for n cases (resize keeps nothing); then fill with setCase / setValue.
    void resize(int n);
    /// Case i: attributeCount() values from row.
    void setCase(int i, const float* row, int cls, double weight = 1.0);
    void setValue(int i, int a, float v) { m_x(i, a) = v; }
    void setClass(int i, int cls) { m_y(i) = cls; }
    void setWeight(int i, double w) { m_w(i) = w; }
    /// Renames the classes (as many as before: the cases keep their class indices).
    void setClasses(QStringList classes) { m_classes = std::move(classes); }

    const Eigen::MatrixXf& x() const { return m_x; }
    Eigen::MatrixXf& x() { return m_x; }
    const Eigen::VectorXi& y() const { return m_y; }
    const Eigen::VectorXd& weights() const { return m_w; }
    float value(int i, int a) const { return m_x(i, a); }
    int cls(int i) const { return m_y(i); }
    double weight(int i) const { return m_w(i); }
    double totalWeight() const { return m_w.sum(); }
    /// Weight per class.
    Eigen::VectorXd classWeights() const;

    /// Identical cases (same values, same class) merged into one, weights summed. Order: first seen.
    Dataset compact() const;
    /// The cases whose index is listed, in that order.
    Dataset subset(const std::vector<int>& rows) const;
    /// For every case, the first case identical to it (same values, same class; itself when none before).
    std::vector<int> firstIdentical() const;
    /// Exactly subset(rows).compact(), without comparing the cases again: `first` is firstIdentical()
    /// (made once for all the subsets of one data set, e.g. every fold of leave-one-day-out).
    Dataset compactSubset(const std::vector<int>& rows, const std::vector<int>& first) const;

private:
    std::vector<Attribute> m_attributes;
    QStringList m_classes;
    Eigen::MatrixXf m_x;
    Eigen::VectorXi m_y;
    Eigen::VectorXd m_w;
};

} // namespace ts::learn
