// GoogleTest with a Qt event loop: the drivers are QObjects that need one.
#include <QCoreApplication>

#include <gtest/gtest.h>

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    QCoreApplication::setOrganizationName("rrr-studio-tests");
    QCoreApplication::setApplicationName("test_drive");
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
