#include "guifixture.h"

#include <gtest/gtest.h>
