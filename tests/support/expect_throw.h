#pragma once
// EXPECT_THROW plus a check that the message contains `text`.

#include <gtest/gtest.h>

#include <string>

#define TG_EXPECT_THROW_WITH(statement, exception, text)                                    \
  do {                                                                                      \
    try {                                                                                   \
      statement;                                                                            \
      ADD_FAILURE() << "expected " #exception " containing \"" << (text) << "\"";          \
    } catch (const exception& e) {                                                          \
      EXPECT_NE(std::string(e.what()).find(text), std::string::npos)                        \
          << "message \"" << e.what() << "\" lacks \"" << (text) << "\"";                   \
    }                                                                                       \
  } while (false)
