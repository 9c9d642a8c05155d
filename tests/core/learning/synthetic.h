#pragma once
// Synthetic data sets for the learner's tests: known concepts, optional label noise, fixed seeds.

#include "core/learning/dataset.h"

#include <functional>
#include <random>

namespace ts::test {

/// n cases of `binary` two-state attributes (Off/On) and `numeric` continuous ones in [0, 10);
/// the class (0 "No", 1 "Yes") is truth(row), flipped with probability noise. With jitter > 0 the
/// learner sees the numeric attributes blurred by Gaussian noise of that deviation (a noisy sensor).
inline learn::Dataset synthetic(int n, int binary, int numeric, const std::function<int(const float*)>& truth,
                                double noise = 0, unsigned seed = 1, float jitter = 0)
{
    std::vector<learn::Attribute> attrs;
    for (int a = 0; a < binary; ++a)
        attrs.push_back(learn::Attribute::discrete(QString(QChar('A' + a)),
                                                   {QStringLiteral("Off"), QStringLiteral("On")}));
    for (int a = 0; a < numeric; ++a)
        attrs.push_back(learn::Attribute::continuous(QStringLiteral("X%1").arg(a + 1)));
    learn::Dataset d(attrs, {QStringLiteral("No"), QStringLiteral("Yes")});
    d.resize(n);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(0.0f, 10.0f);
    std::bernoulli_distribution coin(0.5), flip(noise);
    std::vector<float> row(static_cast<size_t>(binary + numeric));
    for (int i = 0; i < n; ++i) {
        for (int a = 0; a < binary; ++a)
            row[static_cast<size_t>(a)] = coin(rng) ? 1.0f : 0.0f;
        for (int a = 0; a < numeric; ++a)
            row[static_cast<size_t>(binary + a)] = u(rng);
        int cls = truth(row.data());
        if (noise > 0 && flip(rng))
            cls = 1 - cls;
        if (jitter > 0) {
            std::normal_distribution<float> blur(0.0f, jitter);
            for (int a = 0; a < numeric; ++a)
                row[static_cast<size_t>(binary + a)] += blur(rng);
        }
        d.setCase(i, row.data(), cls);
    }
    return d;
}

/// Share of cases a classifier gets right.
inline double accuracy(const learn::Dataset& d, const std::function<int(const float*)>& predict)
{
    const learn::RowMatrix rows = d.x();
    int right = 0;
    for (int i = 0; i < d.size(); ++i)
        right += predict(rows.row(i).data()) == d.cls(i);
    return d.size() ? static_cast<double>(right) / d.size() : 0;
}

} // namespace ts::test
