// GoogleTest with a Qt event loop: the drivers and the controller are QObjects that need
// one. The application name is the executable's (Qt's default), so two test programs
// running at once keep their settings apart.
#include <QCoreApplication>

#include <gtest/gtest.h>

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    QCoreApplication::setOrganizationName("rrr-studio-tests");
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
