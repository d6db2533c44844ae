#ifndef OSGRT_TESTS_COLLECT_COLLECTTESTSUPPORT_H
#define OSGRT_TESTS_COLLECT_COLLECTTESTSUPPORT_H

// Minimal check macros for the collect tests: each failed check prints where and what, and
// finishChecks() turns the tally into the exit status CTest reads.

#include <osg/Array>
#include <osg/Vec2>
#include <osg/Vec3d>
#include <osg/Vec4>
#include <osg/io_utils>

#include <cmath>
#include <initializer_list>
#include <iostream>
#include <sstream>
#include <string>

namespace osgrt_test
{

inline int& checkCount()
{
    static int count = 0;
    return count;
}

inline int& failureCount()
{
    static int count = 0;
    return count;
}

inline void report(bool passed, const char* file, int line, const std::string& what)
{
    ++checkCount();
    if (passed) return;
    ++failureCount();
    std::cerr << file << ":" << line << ": FAILED " << what << std::endl;
}

inline bool near(double a, double b, double tolerance)
{
    return std::fabs(a - b) <= tolerance;
}

inline bool near(const osg::Vec3d& a, const osg::Vec3d& b, double tolerance)
{
    return near(a.x(), b.x(), tolerance) && near(a.y(), b.y(), tolerance) &&
           near(a.z(), b.z(), tolerance);
}

inline bool near(const osg::Vec4& a, const osg::Vec4& b, double tolerance)
{
    return near(a.x(), b.x(), tolerance) && near(a.y(), b.y(), tolerance) &&
           near(a.z(), b.z(), tolerance) && near(a.w(), b.w(), tolerance);
}

inline bool near(const osg::Vec2& a, const osg::Vec2& b, double tolerance)
{
    return near(a.x(), b.x(), tolerance) && near(a.y(), b.y(), tolerance);
}

template <class T> std::string show(const T& value)
{
    std::ostringstream text;
    text << value;
    return text.str();
}

/// osg::TemplateArray has no initializer-list constructor in OSG 3.6.
template <class ArrayT>
osg::ref_ptr<ArrayT> makeArray(std::initializer_list<typename ArrayT::ElementDataType> values,
                               osg::Array::Binding binding = osg::Array::BIND_PER_VERTEX)
{
    osg::ref_ptr<ArrayT> array = new ArrayT(binding);
    for (const auto& value : values)
        array->push_back(value);
    return array;
}

inline int finishChecks(const char* testName)
{
    std::cout << testName << ": " << checkCount() << " checks, " << failureCount() << " failed"
              << std::endl;
    return failureCount() == 0 && checkCount() > 0 ? 0 : 1;
}

} // namespace osgrt_test

#define CHECK(condition) osgrt_test::report((condition), __FILE__, __LINE__, #condition)

#define FAIL(message) osgrt_test::report(false, __FILE__, __LINE__, message)

#define CHECK_EQ(actual, expected)                                                                 \
    osgrt_test::report((actual) == (expected), __FILE__, __LINE__,                                 \
                       std::string(#actual " == " #expected ": got ") + osgrt_test::show(actual) + \
                           ", expected " + osgrt_test::show(expected))

#define CHECK_NEAR(actual, expected, tolerance)                                                    \
    osgrt_test::report(osgrt_test::near((actual), (expected), (tolerance)), __FILE__, __LINE__,    \
                       std::string(#actual " ~ " #expected ": got ") + osgrt_test::show(actual) +  \
                           ", expected " + osgrt_test::show(expected))

#endif
