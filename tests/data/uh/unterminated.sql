CREATE TABLE `Sequences` (`name` text);
INSERT INTO `Sequences` VALUES ('never closed);
