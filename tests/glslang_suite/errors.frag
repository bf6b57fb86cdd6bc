int main(int foo)
{
    return 1;
}
