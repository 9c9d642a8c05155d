-- nothing but a comment
CREATE TABLE `Other` (`x` int);
