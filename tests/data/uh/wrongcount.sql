CREATE TABLE `Sequences` (`name` text, `priority` int);

INSERT INTO `Sequences` VALUES ('a',1),('b');
