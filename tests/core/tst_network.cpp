// The network against the paper's Table 1, layer by layer.
#include "TestSupport.h"
#include "net/InbetweenNet.h"
#include "net/LayerTable.h"
#include "training/Precision.h"

#include <QtTest>

using namespace ib;

class TestNetwork : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void initTestCase() { test::useTestThreads(); }

    void tableMatchesPaper_data()
    {
        QTest::addColumn<int>("row");
        QTest::addColumn<int>("nc0");
        QTest::addColumn<int>("nc1");
        QTest::addColumn<int>("stride");
        QTest::addColumn<int>("divisor");
        // Typed from Table 1 of the paper (ℓ, nc0, nc1, s, size).
        const int rows[30][5] = {
            {0, 0, 6, 2, 1}, {1, 0, 8, 1, 2}, {2, 0, 8, 1, 2}, {3, 6, 8, 2, 2}, {4, 40, 8, 1, 4},
            {5, 80, 16, 1, 4}, {6, 80, 16, 2, 4}, {7, 160, 32, 1, 8}, {8, 160, 32, 1, 8}, {9, 160, 32, 2, 8},
            {10, 160, 32, 1, 16}, {11, 320, 64, 1, 16}, {12, 640, 128, 1, 16}, {13, 640, 128, 1, 16}, {14, 640, 128, 1, 16},
            {15, 640, 128, 1, 16}, {16, 320, 64, 1, 16}, {17, 160, 32, 1, 16}, {18, 160, 32, 1, 8}, {19, 160, 32, 1, 8},
            {20, 80, 16, 1, 8}, {21, 80, 16, 1, 4}, {22, 80, 16, 1, 4}, {23, 40, 8, 1, 4}, {24, 40, 8, 1, 2},
            {25, 40, 8, 1, 2}, {26, 3, 24, 1, 2}, {27, 0, 24, 1, 1}, {28, 0, 24, 1, 1}, {29, 0, 3, 0, 1}};
        for (const auto &r : rows)
            QTest::addRow("row %d", r[0]) << r[0] << r[1] << r[2] << r[3] << r[4];
    }
    void tableMatchesPaper()
    {
        QFETCH(int, row);
        QFETCH(int, nc0);
        QFETCH(int, nc1);
        QFETCH(int, stride);
        QFETCH(int, divisor);
        const LayerRow &r = paperLayerTable()[size_t(row)];
        QCOMPARE(r.lowChannels, nc0);
        QCOMPARE(r.highChannels, nc1);
        QCOMPARE(r.stride, stride);
        QCOMPARE(r.sizeDivisor, divisor);
    }

    // Each convolution's weight shape follows the table: high-res layers 3..26
    // also read the low-res tensor of the same index.
    void convolutionShapes()
    {
        InbetweenNet net(NetworkConfig{});
        std::map<std::string, torch::Tensor> weights;
        for (const auto &p : net->named_parameters())
            weights[p.key()] = p.value();
        const auto &t = paperLayerTable();
        for (int l = 0; l <= 28; ++l) {
            const torch::Tensor w = weights.at("high" + std::to_string(l) + ".weight");
            const int expectedIn = t[size_t(l)].highChannels + ((l >= 3 && l <= 26) ? t[size_t(l)].lowChannels : 0);
            QCOMPARE(int(w.size(0)), t[size_t(l + 1)].highChannels);
            QCOMPARE(int(w.size(1)), expectedIn);
            QCOMPARE(int(w.size(2)), 3);
            QCOMPARE(int(w.size(3)), 3);
        }
        for (int l = 3; l <= 25; ++l) {
            const torch::Tensor w = weights.at("low" + std::to_string(l) + ".weight");
            QCOMPARE(int(w.size(0)), t[size_t(l + 1)].lowChannels);
            QCOMPARE(int(w.size(1)), t[size_t(l)].lowChannels);
        }
        QCOMPARE(weights.count("low26.weight"), size_t(0));
        QCOMPARE(weights.count("high29.weight"), size_t(0));
    }

    // Σ over layers of 9·in·out + out, worked out from the table separately
    // (high: 29 layers, low: 23 layers): 21,496,734 — "about 21.5 million".
    void parameterCountAtWidthOne()
    {
        InbetweenNet net(NetworkConfig{});
        QCOMPARE(parameterCount(*net), int64_t(21496734));
    }

    // Σ 9·in·out / (output pixel area relative to the full image) = 126,810
    // multiply-adds per full-size pixel — SPEC.md's "about 1.27×10^5".
    void multiplyAddsPerPixel()
    {
        QCOMPARE(ib::multiplyAddsPerPixel(NetworkShape{}), 126810.0);
    }

    // Sizes at every stage: output at full size, low-res output at half size.
    void outputSizes()
    {
        NetworkConfig config;
        config.shape.width = 0.125;
        InbetweenNet net(config);
        torch::NoGradGuard noGrad;
        const torch::Tensor a = torch::rand({2, 3, 48, 80});
        const NetOutput out = net->forward(a, a);
        QCOMPARE(out.high.sizes().vec(), (std::vector<int64_t>{2, 3, 48, 80}));
        QCOMPARE(out.low.sizes().vec(), (std::vector<int64_t>{2, 3, 24, 40}));
        QVERIFY(out.high.min().item<float>() >= 0.f); // ReLU on the output, as in the paper
    }

    // Under bf16 autocast (how the app trains and generates in bf16) the
    // output layers run in fp32: outputs come back as fp32 values off bf16's
    // 1/256 grid near white, and within bf16's error of the fp32 forward.
    void outputLayersStayFp32UnderAutocast()
    {
        NetworkConfig config;
        config.shape.width = 0.125;
        torch::manual_seed(3);
        InbetweenNet net(config);
        torch::NoGradGuard noGrad;
        const torch::Tensor a = 0.9f + 0.1f * torch::rand({1, 3, 32, 48});
        const torch::Tensor b = 0.9f + 0.1f * torch::rand({1, 3, 32, 48});
        const NetOutput reference = net->forward(a, b);
        NetOutput mixed;
        {
            PrecisionScope bf16(Precision::BFloat16, torch::kCPU);
            mixed = net->forward(a, b);
        }
        QCOMPARE(mixed.high.scalar_type(), torch::kFloat);
        QCOMPARE(mixed.low.scalar_type(), torch::kFloat);
        // ReLU zeroes part of the output (zero is on every grid): look at the rest.
        const torch::Tensor positive = mixed.high.gt(0);
        QVERIFY(positive.sum().item<int64_t>() > 100);
        const torch::Tensor onBf16Grid = mixed.high.to(torch::kBFloat16).to(torch::kFloat).eq(mixed.high).logical_and(positive);
        QVERIFY(onBf16Grid.sum().item<int64_t>() < positive.sum().item<int64_t>() / 2);
        const float scale = reference.high.abs().max().item<float>();
        QVERIFY(scale > 0.f);
        QVERIFY((mixed.high - reference.high).abs().max().item<float>() < 0.05f * scale);
        // Autocast is still on for whatever runs after the network in that scope.
        PrecisionScope bf16(Precision::BFloat16, torch::kCPU);
        net->forward(a, b);
        QVERIFY(at::autocast::is_cpu_enabled());
    }

    void widthMultiplierScalesHiddenOnly()
    {
        NetworkShape s;
        s.width = 0.25;
        QCOMPARE(s.highChannels(0), 6);   // input images
        QCOMPARE(s.highChannels(29), 3);  // output image
        QCOMPARE(s.lowChannels(3), 6);    // half-size drawings
        QCOMPARE(s.lowChannels(26), 3);   // low-res output image
        QCOMPARE(s.lowChannels(12), 160); // 640/4
        QCOMPARE(s.highChannels(12), 32); // 128/4
        s.width = 1;
        s.lowStreamWidth = 2; // scan-rotate doubles the low-res hidden channels
        QCOMPARE(s.lowChannels(12), 1280);
        QCOMPARE(s.highChannels(12), 128);
    }

    // The residual variant starts as the mean of its inputs: (0.2 + 0.6)/2.
    void residualStartsAtInputMean()
    {
        NetworkConfig config;
        config.shape.width = 0.125;
        config.residual = true;
        config.output = OutputActivation::Identity;
        InbetweenNet net(config);
        torch::NoGradGuard noGrad;
        const NetOutput out = net->forward(torch::full({1, 3, 32, 32}, 0.2f), torch::full({1, 3, 32, 32}, 0.6f));
        QVERIFY((out.high - 0.4f).abs().max().item<float>() < 1e-6f);
        QVERIFY((out.low - 0.4f).abs().max().item<float>() < 1e-6f);
    }

    // Residual from the first input: an untrained network returns the first
    // input unchanged (0.2), whatever the second is.
    void residualFromFirstStartsAtFirstInput()
    {
        NetworkConfig config;
        config.shape.width = 0.125;
        config.residual = true;
        config.residualFromFirst = true;
        config.output = OutputActivation::Identity;
        InbetweenNet net(config);
        torch::NoGradGuard noGrad;
        const NetOutput out = net->forward(torch::full({1, 3, 32, 32}, 0.2f), torch::full({1, 3, 32, 32}, 0.6f));
        QVERIFY((out.high - 0.2f).abs().max().item<float>() < 1e-6f);
        QVERIFY((out.low - 0.2f).abs().max().item<float>() < 1e-6f);
    }

    // He initialisation: weight std ≈ sqrt(2 / fan_in), biases zero.
    void heInitialisation()
    {
        torch::manual_seed(3);
        InbetweenNet net(NetworkConfig{});
        for (const auto &p : net->named_parameters()) {
            if (p.key() == "high12.weight") {
                const double fanIn = 9.0 * (128 + 640);
                QVERIFY(std::abs(p.value().std().item<double>() - std::sqrt(2.0 / fanIn)) < 0.002);
            }
            if (p.key().find("bias") != std::string::npos)
                QCOMPARE(p.value().abs().max().item<float>(), 0.f);
        }
    }
};

QTEST_GUILESS_MAIN(TestNetwork)
#include "tst_network.moc"
